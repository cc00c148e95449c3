"""Problem, Scenario, Checker and every result pickle and deep-copy; the
copies are equal and give the same answers; results are JSON-serialisable."""

import copy
import json
import pickle

import numpy as np
import pytest

import steadfast as sf

STATIC = ["case1-torque", "case6-two-face", "fig4-7"]
MOTION = ["case2-1c1l", "case3-2c1l", "case4-3c2l", "case5-4c4l"]


def roundtrips(x):
    return [pickle.loads(pickle.dumps(x, protocol=proto)) for proto in (2, pickle.HIGHEST_PROTOCOL)] + [
        copy.deepcopy(x),
        copy.copy(x),
    ]


def test_problem_pickles_bit_for_bit():
    tilted = sf.Problem(
        np.array([[0, 0, 0], [0.05, 0.01, 0.002], [0.04, 0.06, -0.001], [-0.01, 0.05, 0.003]]),
        normals=np.array([[0.1, 0.2, 1.0], [0, 0.3, 1.0], [-0.2, 0, 1.0], [0.05, -0.1, 1.0]]),
        mu=[0.3, 0.5, 0.2, 0.7],
        friction="pyramid:6",
        reference_point=[0.1, -0.2, 0.3],
        tangents=np.array([[1, 1, 0], [1, 0, 0], [0, 1, 0], [1, -1, 0.2]]),
    )
    for p in (tilted, sf.standard_instance(13, "cone"), sf.Problem(np.eye(3), mu=0.25)):
        for q in roundtrips(p):
            assert isinstance(q, sf.Problem)
            assert q == p and not (q != p)
            for name in ("points", "normals", "tangents", "mu"):
                np.testing.assert_array_equal(getattr(q, name), getattr(p, name))
            assert q.friction == p.friction and q.reference_point == p.reference_point


def test_problem_pickles_random_numbers_exactly():
    """Full-precision coordinates, normals, tangents and μ survive the JSON
    of the state to the last bit."""
    rng = np.random.default_rng(21)
    for _ in range(50):
        n = int(rng.integers(3, 9))
        pts = rng.normal(0, 0.1, (n, 3))
        normals = rng.normal(0, 0.2, (n, 3)) + [0, 0, 1]
        tangents = rng.normal(0, 1, (n, 3))
        p = sf.Problem(pts, normals=normals, tangents=tangents, mu=rng.uniform(0.05, 1.5, n),
                       reference_point=rng.normal(0, 1, 3))
        q = pickle.loads(pickle.dumps(p))
        assert q == p
        assert q.points.tobytes() == p.points.tobytes() and q.tangents.tobytes() == p.tangents.tobytes()


def test_problem_equality_sees_every_part():
    sq = np.array([[0, 0, 0], [0.06, 0, 0], [0.06, 0.06, 0], [0, 0.06, 0]], dtype=float)
    p = sf.Problem(sq, mu=0.3)
    assert p == sf.Problem(sq.copy(), mu=0.3)
    assert p != sf.Problem(sq, mu=0.31)
    assert p != p.with_friction("cone")
    assert p != sf.Problem(sq, mu=0.3, reference_point=[0.03, 0.03, 0])
    moved = sq.copy()
    moved[2, 0] += 1e-12
    assert p != sf.Problem(moved, mu=0.3)
    assert p != "a problem" and p != None  # noqa: E711


@pytest.mark.parametrize("name", STATIC + MOTION)
def test_scenarios_pickle_and_analyse_the_same(root, name):
    sc = sf.load_scenario(str(root / f"scenarios/thesis/{name}.toml"))
    for s2 in roundtrips(sc):
        assert repr(s2) == repr(sc)
        assert s2.problem() == sc.problem()
        if sc.is_motion:
            a, b = sf.analyze(s2, potential_only=True, step=1.0), sf.analyze(sc, potential_only=True, step=1.0)
            assert a.to_dict() == b.to_dict()
        else:
            assert sf.check(s2).data == sf.check(sc).data


def test_a_motion_problem_pickles_exactly(root):
    p = sf.load_scenario(str(root / "scenarios/thesis/case4-3c2l.toml")).problem()
    for q in roundtrips(p):
        assert q == p


def test_checker_pickles_with_its_problem():
    p = sf.standard_instance(8)
    c = sf.Checker(p)
    w = np.tile(sf.standard_load(), (50, 1))
    w[:, :2] += np.linspace(-3, 3, 50)[:, None]
    for c2 in roundtrips(c):
        assert type(c2) is sf.Checker
        assert c2.problem == p
        np.testing.assert_array_equal(c2.many(w), c.many(w))


def test_results_pickle_and_are_json_serialisable(root):
    p = sf.standard_instance(4)
    rep = sf.check(p, reaction=sf.standard_load())
    v = sf.potential(p, sf.standard_load())
    u = sf.potential(p, [0, 0, -1, 0, 0, 0])
    m = sf.analyze(str(root / "scenarios/thesis/case2-1c1l.toml"), step=2.0)
    for r in (rep, v, u, m):
        for r2 in roundtrips(r):
            assert type(r2) is type(r)
            assert r2.to_dict() == r.to_dict()
        d = r.to_dict()
        # Strict JSON: no NaN, no numpy types.
        assert json.loads(json.dumps(d, allow_nan=False)) == d
    assert rep.to_dict() == rep.data and rep.to_dict() is not rep.data
    assert v.to_dict()["verdict"] == "stable" and len(v.to_dict()["forces"]) == 4
    assert u.to_dict()["certificate"]["load_value"] < 0
    assert m.to_dict()["executable"] == m.executable
    # A step without PS is NaN in the arrays and None (null) in the dict.
    assert np.isnan(m.percentage).any() == (None in m.to_dict()["percentage"])
