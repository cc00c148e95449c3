"""Shared fixtures: the repository root and the CLI binary the figures are compared with."""

import json
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SOURCE = ROOT / "python"

# `python -m pytest` run inside python/ puts that folder first on sys.path,
# and `import steadfast` would then find the source package (without its
# compiled _native, or a stale one) instead of the installed wheel: the
# tests test what is installed.
sys.path[:] = [p for p in sys.path if pathlib.Path(p or ".").resolve() != SOURCE]

import steadfast  # noqa: E402

if os.environ.get("STEADFAST_TEST_INSTALLED"):
    # scripts/test.d/python.sh: the wheel, installed into the test venv.
    where = pathlib.Path(steadfast.__file__).resolve()
    assert pathlib.Path(sys.prefix).resolve() in where.parents, (
        f"steadfast imported from {where}, not from the venv {sys.prefix}"
    )


def cli_binary() -> pathlib.Path:
    """The `steadfast` CLI: $STEADFAST_BIN, else target/debug/steadfast (built by cargo test)."""
    return pathlib.Path(os.environ.get("STEADFAST_BIN", ROOT / "target" / "debug" / "steadfast"))


@pytest.fixture(scope="session")
def cli():
    exe = cli_binary()
    if not exe.exists():
        pytest.fail(f"the CLI binary {exe} is missing: run `cargo build -p steadfast-cli` or set STEADFAST_BIN")

    def run(*args: str) -> dict:
        out = subprocess.run([str(exe), *args, "--format", "json"], cwd=ROOT, capture_output=True, text=True)
        assert out.returncode == 0, out.stderr
        return json.loads(out.stdout)

    return run


@pytest.fixture(scope="session")
def root() -> pathlib.Path:
    return ROOT
