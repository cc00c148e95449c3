#!/usr/bin/env bash
# The project's one test command (docs/getting-started.md, "Two commands"): the Rust tests, then
# every extra suite in scripts/test.d/ (each installs what it needs itself:
# a Python venv, npm packages, Debian's chromium, …; apt packages through
# scripts/apt-install.sh, with sudo when not root).
# docs/build-and-test-times.md says how long it takes and what it installs.
set -euo pipefail
cd "$(dirname "$0")/.."
# One from-scratch build per run: incremental caches would double target/
# (3 GB of 7 in a measured run) and save nothing here.
export CARGO_INCREMENTAL="${CARGO_INCREMENTAL:-0}"
# Every test, the CLI with its `simulate` command (rapier) included …
start=$SECONDS
cargo test --workspace --locked --features steadfast-cli/simulate
echo "== cargo test --workspace took $((SECONDS - start)) s"
# … and the default CLI, built without it, refusing that command in words.
# --workspace keeps the dependencies' features as above (steadfast-sim's
# rapier asks nalgebra for more), so only steadfast-cli is rebuilt; the
# other integration binaries are fresh and the filter selects none of theirs.
cargo test --locked --workspace --test integration -- simulate_refused_without_the_feature
shopt -s nullglob
# Each suite's wall time, for docs/build-and-test-times.md.
begin=$SECONDS
for step in scripts/test.d/*.sh; do
  echo "== $step"
  start=$SECONDS
  bash "$step"
  echo "== $step took $((SECONDS - start)) s"
done
echo "== the suites of scripts/test.d took $((SECONDS - begin)) s"
echo "== the test command took $SECONDS s"
