#!/usr/bin/env bash
# The planning guide's pictures of whole plans (docs/planning.md): plans
# with the release CLI, writes each plan's viewer page (`plan --view`) and
# saves it drawn at a chosen instant with the viewer tests' headless
# chromium (viewer-tests/picture.js). Installs what it needs, as
# scripts/test.d/viewer.sh does. Not part of the test command: it takes
# about two minutes of planning. OUT=DIR writes the pictures there (default
# docs/img).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/browser-suite.sh viewer-tests
cargo build --release --locked -p steadfast-cli
bin=${CARGO_TARGET_DIR:-$PWD/target}/release/steadfast
out=${OUT:-$PWD/docs/img}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# name, problem, instant drawn (s; empty: the last)
while read -r name problem at; do
  "$bin" plan "scenarios/planning/$problem" --view "$work/$name.html" >/dev/null
  node viewer-tests/picture.js "$work/$name.html" "$out/$name.png" ${at:+"$at"}
  echo "$out/$name.png"
done <<'LIST'
viewer-plan-climb-2d-faces-up 4l4c-step-2d-faces-up.toml
viewer-plan-translate-time 3l3c-translate-time.toml 7
viewer-plan-climb-d 4l4c-step.toml
LIST
