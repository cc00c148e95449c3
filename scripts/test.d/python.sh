#!/usr/bin/env bash
# Python package (python/): a wheel built with the settings of the
# workspace's test profile (python/Cargo.toml's dev profile: it reuses the
# dependencies `cargo test` compiled in the same target folder), tagged for
# this machine only (the manylinux tag is the release build's), installed into a venv of the test dependencies
# (python/requirements-test.txt, created once by scripts/python-venv.sh),
# then pytest (Cases 1-6 against the CLI's JSON, errors, numpy input,
# pickling, the Checker, threads, the peers, the Ray tests on 2 workers),
# mypy.stubtest on the stubs and the notebook python/examples/stability-tour.ipynb
# (nbclient). The release artefacts (the manylinux2014 wheel, the sdist) and
# the crate's fmt and clippy are CI's: scripts/python-release.sh.
set -euo pipefail
cd "$(dirname "$0")/../.."
ROOT=$PWD
TARGET=${CARGO_TARGET_DIR:-$ROOT/target}
export CARGO_TARGET_DIR="$TARGET"
BUILD_VENV=$(scripts/python-venv.sh py-build python/requirements-build.txt)
TEST_VENV=$(scripts/python-venv.sh py-test python/requirements-test.txt)
OUT=$TARGET/py-dist-test
rm -rf "$OUT"
export PYO3_PYTHON="$BUILD_VENV/bin/python"
"$BUILD_VENV/bin/maturin" build --locked --compatibility linux -m python/Cargo.toml -o "$OUT"
shopt -s nullglob
wheels=("$OUT"/steadfast_stability-*.whl)
shopt -u nullglob
[ "${#wheels[@]}" -eq 1 ] || {
  echo "python.sh: expected one wheel in $OUT:" >&2
  ls "$OUT" >&2
  exit 1
}
"$TEST_VENV/bin/python" -m pip install -q --force-reinstall --no-deps "${wheels[0]}"
bash scripts/python-tests.sh "$TEST_VENV"
