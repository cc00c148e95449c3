#!/usr/bin/env bash
# The project's one test command (docs/getting-started.md, "Two commands"): the Rust tests, then
# every extra suite in scripts/test.d/ (each installs what it needs itself:
# a Python venv, npm packages, Debian's chromium, …).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo test --workspace --locked
shopt -s nullglob
for step in scripts/test.d/*.sh; do
  echo "== $step"
  bash "$step"
done
