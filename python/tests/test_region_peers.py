"""The CoM's equilibrium region against pypoman's Bretl projection on 200
random contact sets (flat, tilted, non-coplanar): pypoman's polygon lies
inside steadfast's and every steadfast vertex beyond it carries forces that
hold the body there, re-checked in numpy (python/bench/region_peers.py
exits 1 otherwise). No timing is asserted: the script's table has it."""

import os
import pathlib
import re
import subprocess
import sys

import pytest

try:
    import pypoman  # noqa: F401
except ImportError:
    if os.environ.get("STEADFAST_REQUIRE_PEERS"):
        raise
    pytest.skip("pypoman is not installed", allow_module_level=True)

SCRIPT = pathlib.Path(__file__).resolve().parents[1] / "bench" / "region_peers.py"


def test_pypoman_polygons_lie_inside_steadfasts_and_every_difference_has_a_witness():
    out = subprocess.run([sys.executable, str(SCRIPT), "--sets", "200", "--rounds", "1"],
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    m = re.search(r"\| (\d+) \| all \|", out.stdout)
    assert m and int(m.group(1)) == 200, out.stdout
    regions = re.search(r"'polygon': (\d+)", out.stdout)
    assert regions and int(regions.group(1)) >= 150, out.stdout
    assert "unsettled differences: 0" in out.stdout, out.stdout
