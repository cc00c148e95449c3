#!/usr/bin/env bash
# Python package (python/, issue 12): its own venv (target/py-venv), fmt and
# clippy of the PyO3 crate (not a workspace member: python/Cargo.toml says
# why), the abi3 wheel built and installed, then pytest (Cases 1-6 against
# the CLI's JSON, errors, numpy input, threads, the Ray sweep on 2 workers).
set -euo pipefail
cd "$(dirname "$0")/../.."
ROOT=$PWD
TARGET=${CARGO_TARGET_DIR:-$ROOT/target}
VENV=$TARGET/py-venv
PY=${PYTHON:-python3}

if ! command -v "$PY" >/dev/null || ! "$PY" -c 'import ensurepip, venv' 2>/dev/null; then
  scripts/apt-install.sh python3 python3-venv python3-dev
  PY=python3
fi
[ -x "$VENV/bin/python" ] || "$PY" -m venv "$VENV"
"$VENV/bin/python" -m pip install -q --upgrade pip
"$VENV/bin/python" -m pip install -q maturin numpy pytest scipy clarabel hpp-centroidal-dynamics ray

export PYO3_PYTHON="$VENV/bin/python"
# The workspace's target folder: the library and most dependencies are
# already built there (by clippy, and in release by the examples step).
export CARGO_TARGET_DIR="$TARGET"
cargo fmt --manifest-path python/Cargo.toml --check
cargo clippy --manifest-path python/Cargo.toml --locked --all-targets -- -D warnings

# The abi3 wheel (one file for every CPython >= 3.9), installed into the venv.
rm -rf "$TARGET"/py-wheels
"$VENV/bin/maturin" build --release --locked -m python/Cargo.toml -o "$TARGET"/py-wheels -q
ls "$TARGET"/py-wheels/steadfast-*-cp39-abi3-*.whl >/dev/null
"$VENV/bin/python" -m pip install -q --force-reinstall --no-deps "$TARGET"/py-wheels/steadfast-*.whl

# The CLI the figures are compared with (cargo test --workspace built it).
export STEADFAST_BIN=${STEADFAST_BIN:-$TARGET/debug/steadfast}
[ -x "$STEADFAST_BIN" ] || cargo build -p steadfast-cli --locked

# The installed wheel is tested, not the source tree: the pytest script
# (unlike `python -m pytest`) does not put the working directory on sys.path.
set +e
"$VENV/bin/pytest" -q -p no:cacheprovider -c python/pytest.ini --rootdir python python/tests
rc=$?
set -e
if [ "$rc" -eq 5 ]; then
  echo "python.sh: pytest collected no tests" >&2
  exit 1
fi
exit "$rc"
