"""The figures of the thesis Cases 1-6 through Python equal the CLI's JSON.

Cases 1 and 6 (and Fig. 4.7) are static scenarios: `check` must return the
document of `steadfast check --format json` field for field. Cases 2-5 are
motions: `analyze` must give the instants, loads, classes, PS and intervals
of `steadfast analyze --format json`.
"""

import math

import numpy as np
import pytest

import steadfast as sf

STATIC = ["case1-torque", "case6-two-face", "fig4-7"]
MOTION = ["case2-1c1l", "case3-2c1l", "case4-3c2l", "case5-4c4l"]


@pytest.mark.parametrize("name", STATIC)
@pytest.mark.parametrize("bounds", [False, True])
def test_static_case_report_equals_cli_json(cli, root, name, bounds):
    path = f"scenarios/thesis/{name}.toml"
    args = ["check", path] + (["--bounds"] if bounds else [])
    want = cli(*args)
    got = sf.check(sf.load_scenario(str(root / path)), bounds=bounds)
    assert got.data == want


@pytest.mark.parametrize("name", STATIC)
def test_static_case_from_arrays_equals_cli_json(cli, root, name):
    """The same problem rebuilt from numpy arrays (points, normals, μ per contact)."""
    path = f"scenarios/thesis/{name}.toml"
    want = cli("check", path)
    sc = sf.load_scenario(str(root / path))
    p0 = sc.problem()
    p = sf.Problem(p0.points, normals=p0.normals, mu=p0.mu, friction=p0.friction,
                   reference_point=p0.reference_point)
    got = sf.check(p, reaction=sc.reaction())
    w = {k: v for k, v in want.items() if k != "scenario"}
    assert got.data == w
    assert got.verdict == want["potential"]["verdict"]
    assert got.margin == want["margin"]
    assert got.mu_min == want["mu_min"]
    if want["percentage"] is not None:
        assert got.percentage == want["percentage"]["value"]
        assert got.guaranteed == want["guaranteed"]["verdict"]
    if got.verdict == "stable":
        assert got.forces.shape == (len(p), 3)
        np.testing.assert_array_equal(got.forces, np.array(want["potential"]["forces"]))


def test_case1_figures_as_the_thesis_prints_them(root):
    """Case 1 (§4.3): potentially stable, not guaranteed, exact PS = 31/81 =
    38.27 %, μ_min = √2/6 under the 4-sided inscribed pyramid."""
    r = sf.check(sf.load_scenario(str(root / "scenarios/thesis/case1-torque.toml")))
    assert r.verdict == "stable"
    assert r.guaranteed is False
    assert math.isclose(r.percentage, 100 * 31 / 81, rel_tol=1e-12)
    assert math.isclose(r.mu_min, math.sqrt(2) / 6, rel_tol=1e-6)


@pytest.mark.parametrize("name", MOTION)
def test_motion_case_equals_cli_json(cli, root, name):
    path = f"scenarios/thesis/{name}.toml"
    want = cli("analyze", path)
    got = sf.analyze(str(root / path))
    for key in ["scenario", "friction", "mu", "h", "instants", "tolerance", "assessor", "executable"]:
        assert got.data[key] == want[key], key
    np.testing.assert_array_equal(got.contacts, np.array(want["contacts"]))
    steps = want["steps"]
    np.testing.assert_array_equal(got.t, [s["t"] for s in steps])
    np.testing.assert_array_equal(got.F_R, np.array([s["F_R"] for s in steps]))
    np.testing.assert_array_equal(got.M_O, np.array([s["M_O"] for s in steps]))
    np.testing.assert_array_equal(got.theta, np.array([s["theta"] for s in steps]))
    assert got.potential == [s["potential"] for s in steps]
    assert got.klass == [s["class"] for s in steps]
    assert got.guaranteed == [s["guaranteed"] for s in steps]
    pct = [math.nan if s["percentage"] is None else s["percentage"] for s in steps]
    np.testing.assert_array_equal(got.percentage, pct)
    assert [{k: i[k] for k in ("from", "to", "class")} for i in got.intervals] == want["intervals"]


def test_motion_with_overrides_equals_cli_json(cli, root):
    path = "scenarios/thesis/case2-1c1l.toml"
    want = cli("analyze", path, "--step", "0.5", "--friction", "cone", "--potential-only")
    got = sf.analyze(str(root / path), step=0.5, friction="cone", potential_only=True)
    assert got.instants == want["instants"]
    assert got.klass == [s["class"] for s in want["steps"]]
    np.testing.assert_array_equal(got.F_R, np.array([s["F_R"] for s in want["steps"]]))
    assert [{k: i[k] for k in ("from", "to", "class")} for i in got.intervals] == want["intervals"]


@pytest.mark.parametrize("name", ["case1-torque", "case6-two-face"])
def test_equilibrium_region_equals_the_cli_json(cli, root, name):
    path = f"scenarios/thesis/{name}.toml"
    want = cli("region", path)["equilibrium"]
    got = sf.equilibrium_region(sf.load_scenario(str(root / path)))
    assert got == want
    assert got["kind"] == "polygon" and len(got["vertices"]) >= 4


def test_regions_of_a_motion_instant_and_the_guaranteed_and_robust_ones_equal_the_cli_json(cli, root):
    case3 = "scenarios/thesis/case3-2c1l.toml"
    want = cli("region", case3, "--at", "8", "--what", "guaranteed", "--margin", "0.05")
    sc = sf.load_scenario(str(root / case3))
    assert sf.equilibrium_region(sc, at=8.0) == want["equilibrium"]
    assert sf.guaranteed_region(sc, at=8.0) == want["guaranteed"]
    assert sf.robust_region(sc, 0.05, at=8.0) == want["robust"]
    with pytest.raises(sf.InvalidInput) as e:
        sf.equilibrium_region(sc)
    assert e.value.field == "at"
    with pytest.raises(sf.InvalidInput) as e:
        sf.equilibrium_region(sc, at=11.0)
    assert e.value.field == "t"
    case1 = "scenarios/thesis/case1-torque.toml"
    want = cli("region", case1, "--what", "guaranteed", "--margin", "0.01")
    sc = sf.load_scenario(str(root / case1))
    got = sf.guaranteed_region(sc)
    assert got == want["guaranteed"]
    assert got["kind"] == "exact" and got["pieces"] == []
    assert sf.robust_region(sc, 0.01) == want["robust"]
    with pytest.raises(sf.InvalidInput) as e:
        sf.robust_region(sc, -1.0)
    assert e.value.field == "margin"


def test_equilibrium_region_refuses_a_reaction_and_the_cone(root):
    given_as_reaction = sf.load_scenario(str(root / "scenarios/thesis/fig4-7.toml"))
    with pytest.raises(sf.InvalidInput) as e:
        sf.equilibrium_region(given_as_reaction)
    assert e.value.field == "loads"
    case1 = sf.load_scenario(str(root / "scenarios/thesis/case1-torque.toml"))
    with pytest.raises(sf.InvalidInput) as e:
        sf.equilibrium_region(case1, friction="cone")
    assert e.value.field == "friction"
