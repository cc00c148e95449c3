#!/usr/bin/env bash
# The Python suites against the package installed in VENV
# (`scripts/python-tests.sh VENV [PYTEST_ARGS...]`): pytest, mypy.stubtest on
# the stubs, the notebook. With PYTEST_ARGS, pytest runs only those (the
# release wheel's check in scripts/python-release.sh) and the rest is skipped.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
TARGET=${CARGO_TARGET_DIR:-$ROOT/target}
VENV=$1
shift
# The CLI the figures are compared with (cargo test --workspace built it).
export STEADFAST_BIN=${STEADFAST_BIN:-$TARGET/debug/steadfast}
[ -x "$STEADFAST_BIN" ] || cargo build -p steadfast-cli --locked
tests=("$ROOT/python/tests")
[ "$#" -eq 0 ] || tests=("$@")

# From outside the source tree, so nothing but the venv can provide
# `steadfast` (conftest.py also drops python/ from sys.path and, with
# STEADFAST_TEST_INSTALLED, checks where the package came from).
cd "$TARGET"
set +e
STEADFAST_TEST_INSTALLED=1 STEADFAST_REQUIRE_PEERS=1 "$VENV/bin/python" -m pytest -q -p no:cacheprovider \
  -c "$ROOT/python/pytest.ini" --rootdir "$ROOT/python" "${tests[@]}"
rc=$?
set -e
if [ "$rc" -eq 5 ]; then
  echo "python-tests.sh: pytest collected no tests" >&2
  exit 1
fi
[ "$rc" -eq 0 ] || exit "$rc"
[ "$#" -eq 0 ] || exit 0

# The stubs describe what the installed package has (names, signatures).
"$VENV/bin/python" -m mypy.stubtest steadfast --allowlist "$ROOT/python/stubtest-allowlist.txt"

# The notebook, run as Jupyter runs it (nbclient, a kernel of the test
# venv, from its folder); any cell's error fails the step. Its hpp cell
# needs the hpp wheel's libraries, which have no RPATH.
hpp_libs=$("$VENV/bin/python" -c 'import glob, site; print(":".join(d for p in site.getsitepackages() for d in glob.glob(p + "/cmeel.prefix/lib")))')
LD_LIBRARY_PATH="$hpp_libs${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" \
  "$VENV/bin/python" - "$ROOT/python/examples/stability-tour.ipynb" <<'PY'
import os, sys
import nbclient, nbformat
path = sys.argv[1]
nb = nbformat.read(path, as_version=4)
nbclient.NotebookClient(nb, timeout=600, kernel_name="python3",
                        resources={"metadata": {"path": os.path.dirname(path)}}).execute()
print(f"python-tests.sh: {os.path.basename(path)} ran, {sum(c.cell_type == 'code' for c in nb.cells)} code cells")
PY
