#!/usr/bin/env bash
# The Python package's release artefacts, run by CI after the test command
# (.ci/run): fmt and clippy of the PyO3 crate (not a workspace member:
# python/Cargo.toml says why); the manylinux2014 abi3 wheel an index takes,
# built with zig, its tags checked by auditwheel; the sdist, its contents
# checked; then the Cases of python/tests/test_cases.py run against that
# wheel. scripts/test.d/python.sh runs every Python suite on a test build.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
TARGET=${CARGO_TARGET_DIR:-$ROOT/target}
OUT=$TARGET/py-dist
VENV=$(scripts/python-venv.sh py-build python/requirements-build.txt)
TEST_VENV=$(scripts/python-venv.sh py-test python/requirements-test.txt)

export PYO3_PYTHON="$VENV/bin/python"
# The workspace's target folder: the library and most dependencies are
# already built there (by clippy, and in release by the examples step).
export CARGO_TARGET_DIR="$TARGET"
cargo fmt --manifest-path python/Cargo.toml --check
cargo clippy --manifest-path python/Cargo.toml --locked --all-targets -- -D warnings

# The wheel an index takes: abi3 (one file for every CPython >= 3.9),
# manylinux2014 (glibc 2.17: zig links against that glibc's symbols).
rm -rf "$OUT"
# maturin runs zig as `python -m ziglang` with the python on PATH.
PATH="$VENV/bin:$PATH" "$VENV/bin/maturin" build --release --locked --zig --compatibility manylinux2014 \
  -m python/Cargo.toml -o "$OUT" -q
"$VENV/bin/maturin" sdist -m python/Cargo.toml -o "$OUT" >/dev/null
shopt -s nullglob
wheels=("$OUT"/steadfast_stability-*-cp39-abi3-*manylinux2014_x86_64*.whl)
sdists=("$OUT"/steadfast_stability-*.tar.gz)
shopt -u nullglob
if [ "${#wheels[@]}" -ne 1 ] || [ "${#sdists[@]}" -ne 1 ]; then
  echo "python.sh: expected one manylinux2014 abi3 wheel and one sdist in $OUT:" >&2
  ls "$OUT" >&2
  exit 1
fi
wheel=${wheels[0]}
# auditwheel reads the extension's symbol versions and libraries: the
# wheel must be consistent with manylinux_2_17 (= manylinux2014).
show=$("$VENV/bin/auditwheel" show "$wheel")
# (Here-strings, not `echo | grep -q`: grep stops at the first match and
# pipefail would fail on echo's broken pipe.)
flat=$(tr -s ' \n' ' ' <<<"$show")
grep -q 'consistent with the following platform tag: "manylinux_2_17_x86_64"' <<<"$flat" || {
  echo "python.sh: auditwheel does not find $wheel manylinux2014-consistent:" >&2
  echo "$show" >&2
  exit 1
}
# abi3: the extension is the stable-ABI module, the WHEEL file says so,
# and the metadata an index shows is complete.
"$VENV/bin/python" - "$wheel" <<'PY'
import sys, zipfile
z = zipfile.ZipFile(sys.argv[1])
names = z.namelist()
assert "steadfast/_native.abi3.so" in names, names
info = next(n for n in names if n.endswith(".dist-info/WHEEL"))
tags = {l.split(": ", 1)[1] for l in z.read(info).decode().splitlines() if l.startswith("Tag: ")}
assert tags == {"cp39-abi3-manylinux2014_x86_64", "cp39-abi3-manylinux_2_17_x86_64"}, tags
meta = z.read(info.replace("WHEEL", "METADATA")).decode()
head = meta.split("\n\n", 1)[0]
for field in ("Name: steadfast-stability", "Requires-Python: >=3.9", "License-Expression: MIT OR Apache-2.0",
              "License-File: LICENSE-MIT", "License-File: LICENSE-APACHE",
              "Classifier: Programming Language :: Rust", "Author: steadfast developers"):
    assert field in head.splitlines(), (field, head)
assert "Description-Content-Type: text/markdown" in head, head
assert "# steadfast-stability" in meta.split("\n\n", 1)[1], "README.md is not the long description"
for lic in ("LICENSE-MIT", "LICENSE-APACHE"):
    assert any(n.endswith(f".dist-info/licenses/{lic}") for n in names), (lic, names)
PY
# The sdist holds the binding, the library it depends on and the metadata
# files, and its manifests resolve offline against the locked dependencies
# (building it would be a second release build of the library).
listing=$(tar tzf "${sdists[0]}")
for f in pyproject.toml README.md LICENSE-MIT LICENSE-APACHE python/Cargo.toml python/Cargo.lock \
  python/src/lib.rs steadfast/__init__.py steadfast/_native.pyi crates/steadfast/Cargo.toml \
  crates/steadfast/src/lib.rs; do
  grep -q "^steadfast_stability-[^/]*/$f\$" <<<"$listing" || {
    echo "python.sh: the sdist lacks $f" >&2
    exit 1
  }
done
unpacked=$OUT/sdist
mkdir -p "$unpacked"
tar xzf "${sdists[0]}" -C "$unpacked"
cargo metadata --manifest-path "$unpacked"/steadfast_stability-*/python/Cargo.toml \
  --locked --offline --format-version 1 >/dev/null
rm -rf "$unpacked"

# The release wheel under the thesis cases (the full suites ran on the test
# build in the test command).
"$TEST_VENV/bin/python" -m pip install -q --force-reinstall --no-deps "$wheel"
bash scripts/python-tests.sh "$TEST_VENV" "$ROOT/python/tests/test_cases.py"
