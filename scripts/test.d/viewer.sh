#!/usr/bin/env bash
# Browser tests of the 3-D viewer (docs/viewer.md): Debian's chromium driven
# by playwright-core, pages opened from file:// with the network refused.
# Installs chromium (apt) and the npm packages itself; idempotent.
set -euo pipefail
cd "$(dirname "$0")/../.."
scripts/browser-suite.sh viewer-tests
# The debug binary: `cargo test --workspace` has just built it (with the
# test profile; a `cargo build` here would rebuild everything in dev).
target=${CARGO_TARGET_DIR:-$PWD/target}
[ -x "$target"/debug/steadfast ] || cargo build --locked -p steadfast-cli
bin=$target/debug/steadfast
out="$target/viewer-tests"
mkdir -p "$out"
"$bin" view scenarios/thesis/case3-2c1l.toml --step 0.001 -o "$out/case3.html"
"$bin" view scenarios/thesis/case1-torque.toml -o "$out/case1.html"
"$bin" report scenarios/thesis/case3-2c1l.toml -o "$out/report-case3" >/dev/null
"$bin" plan scenarios/planning/4l4c-step-first-cube.toml --view "$out/plan-first-cube.html" >/dev/null
cd viewer-tests
SFV_CASE3="$out/case3.html" SFV_CASE1="$out/case1.html" SFV_REPORT="$out/report-case3/report.html" \
  SFV_PLAN="$out/plan-first-cube.html" node --test
