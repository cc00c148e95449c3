"""loads_from_com: the ground reaction of a moving body from its centroidal
quantities (Newton-Euler about the CoM), the reference point explicit, and
hpp-centroidal-dynamics' verdicts reproduced on random CoM/acceleration
pairs."""

import glob
import json
import os
import subprocess
import sys

import numpy as np
import pytest

import steadfast as sf

G81 = [0.0, 0.0, -9.81]


def test_static_loads_are_eq_4_1():
    p = sf.Problem([[0, 0, 0], [0.06, 0, 0], [0.06, 0.06, 0], [0, 0.06, 0]], mu=0.3)
    com = [0.02, 0.035, 0.04]
    np.testing.assert_allclose(sf.loads_from_com(0.7, com, reference_point=p),
                               sf.ground_reaction(p, 0.7, com), rtol=1e-14, atol=1e-16)
    assert sf.STANDARD_GRAVITY == 9.80665


def test_newton_euler_and_the_reference_point():
    rng = np.random.default_rng(4)
    c, a, dl = rng.normal(size=(3, 20, 3))
    m = 2.5
    o = np.array([0.1, -0.2, 0.3])
    w = sf.loads_from_com(m, c, a, dl, gravity=G81, reference_point=o)
    assert w.shape == (20, 6)
    f = m * (a - np.array(G81))
    np.testing.assert_allclose(w[:, :3], f, rtol=1e-15)
    np.testing.assert_allclose(w[:, 3:], np.cross(c - o, f) + dl, rtol=1e-13, atol=1e-13)
    # Another O: M_O' = M_O + (O − O') × F_R.
    o2 = np.array([-1.0, 0.5, 0.0])
    w2 = sf.loads_from_com(m, c, a, dl, gravity=G81, reference_point=o2)
    np.testing.assert_allclose(w2[:, 3:], w[:, 3:] + np.cross(o - o2, w[:, :3]), rtol=1e-12, atol=1e-12)
    # One row broadcast against many, and row k alone equals row k.
    one = sf.loads_from_com(m, c[3], a[3], dl[3], gravity=G81, reference_point=o)
    np.testing.assert_array_equal(one, w[3])
    np.testing.assert_array_equal(sf.loads_from_com(m, c, a[3], gravity=G81, reference_point=o)[3],
                                  sf.loads_from_com(m, c[3], a[3], gravity=G81, reference_point=o))


def test_loads_from_com_errors_name_the_field():
    with pytest.raises(TypeError):
        sf.loads_from_com(1.0, [0, 0, 0.1])  # O must be chosen
    for kwargs, field in (({"mass": -1.0}, "mass"), ({"mass": "1"}, "mass"), ({"com": [0, 0]}, "com"),
                          ({"com_acc": [[0, 0, np.nan]]}, "com_acc"), ({"dL": np.zeros((2, 2))}, "dL"),
                          ({"gravity": [0, 9.81]}, "gravity"), ({"reference_point": [0, 0]}, "reference_point")):
        args = {"mass": 1.0, "com": [0, 0, 0.1], "reference_point": [0, 0, 0], **kwargs}
        with pytest.raises(sf.InvalidInput) as e:
            sf.loads_from_com(**args)
        assert e.value.field == field, (kwargs, e.value.field)


HPP_ROBUSTNESS = r"""
import json, sys
import numpy as np
import hpp_centroidal_dynamics as hpp
d = json.load(sys.stdin)
eq = hpp.Equilibrium("steadfast-test", d["mass"], 4, hpp.SolverLP.SOLVER_LP_QPOASES)
ok = eq.setNewContacts(np.array(d["points"]), np.array(d["normals"]), d["mu"],
                       hpp.EquilibriumAlgorithm.EQUILIBRIUM_ALGORITHM_LP)
assert ok
out = []
for c, a in zip(d["com"], d["acc"]):
    status, rob = eq.computeEquilibriumRobustness(np.array(c), np.array(a))
    out.append([str(status), float(rob)])
json.dump(out, sys.stdout)
"""


def hpp_env():
    try:
        import hpp_centroidal_dynamics  # noqa: F401
    except ImportError:
        pass
    libs = [d for p in sys.path for d in glob.glob(os.path.join(p, "cmeel.prefix", "lib"))]
    if not libs and not glob.glob(os.path.join(sys.prefix, "lib", "python*", "site-packages",
                                               "hpp_centroidal_dynamics*")):
        if os.environ.get("STEADFAST_REQUIRE_PEERS"):
            pytest.fail("hpp-centroidal-dynamics is not installed (STEADFAST_REQUIRE_PEERS is set)")
        pytest.skip("hpp-centroidal-dynamics is not installed")
    env = dict(os.environ)
    env["LD_LIBRARY_PATH"] = os.pathsep.join(libs + [env.get("LD_LIBRARY_PATH", "")])
    return env


@pytest.mark.parametrize("n", [4, 9])
def test_hpp_check_robust_equilibrium_verdicts_are_reproduced(n):
    """hpp's LP robustness (≥ 0: in equilibrium) of a point mass at c with
    acceleration c̈, about the world origin with g = 9.81, against the
    Checker's verdict on loads_from_com(m, c, c̈) on the same contacts."""
    env = hpp_env()
    p = sf.standard_instance(n)  # centred on the world origin, μ = 0.3, pyramid:4
    rng = np.random.default_rng(n)
    k = 600
    com = np.column_stack([rng.uniform(-0.05, 0.05, (k, 2)), rng.uniform(0.01, 0.2, k)])
    acc = rng.normal(0.0, 2.0, (k, 3))
    mass = 1.7
    req = {"mass": mass, "points": p.points.tolist(), "normals": p.normals.tolist(), "mu": 0.3,
           "com": com.tolist(), "acc": acc.tolist()}
    out = subprocess.run([sys.executable, "-c", HPP_ROBUSTNESS], input=json.dumps(req), env=env,
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    res = json.loads(out.stdout)
    assert all(s.endswith("LP_STATUS_OPTIMAL") for s, _ in res), {s for s, _ in res}
    robustness = np.array([r for _, r in res])
    checker = sf.Checker(p)
    ours = checker.many(sf.loads_from_com(mass, com, acc, gravity=G81, reference_point=[0, 0, 0]))
    clear = np.abs(robustness) > 1e-6  # boundary cases are a tolerance matter, not a verdict
    assert clear.sum() > 0.95 * k
    theirs = robustness >= 0
    assert 0.1 < theirs[clear].mean() < 0.9  # both verdicts occur
    np.testing.assert_array_equal(ours[clear], theirs[clear])
