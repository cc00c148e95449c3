#!/usr/bin/env bash
# Regenerates the README pictures from the CLI. The output is deterministic
# (any build profile gives the same bytes; the plot tests snapshot it).
# Usage: bash docs/img/regenerate.sh   (from anywhere in the repository)
set -euo pipefail
cd "$(dirname "$0")/../.."
run() { cargo run --quiet -p steadfast-cli -- "$@"; }
run plot efficiency -o docs/img/efficiency.svg
run plot mu-min scenarios/thesis/fig4-7.toml -o docs/img/mu-min.svg
run plot region scenarios/thesis/case1-torque.toml -o docs/img/region-case1.svg
run plot motion scenarios/thesis/case3-2c1l.toml --step 0.1 -o docs/img/motion-case3.svg
