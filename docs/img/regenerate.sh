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
# The CoM regions of the thesis cases (docs/regions.md).
run region scenarios/thesis/case1-torque.toml --what ps --grid 40 --margin 0.01 --format svg -o docs/img/regions/case1-torque.svg
run region docs/img/regions/case1-mu0.5.toml --what guaranteed,ps --grid 40 --format svg -o docs/img/regions/case1-mu0.5.svg
run region docs/img/regions/case1-mu0.5-tilted.toml --what guaranteed,ps --grid 40 --format svg -o docs/img/regions/case1-mu0.5-tilted.svg
run region scenarios/thesis/case6-two-face.toml --format svg -o docs/img/regions/case6-two-face.svg
run region scenarios/thesis/case3-2c1l.toml --at 2 --what ps --grid 40 --format svg -o docs/img/regions/case3-t2.svg
run region scenarios/thesis/case3-2c1l.toml --at 8 --what guaranteed,ps --grid 40 --format svg -o docs/img/regions/case3-t8.svg
