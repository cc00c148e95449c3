"""URDF motion scenarios from Python: a scenario file's analysis equals the
CLI's JSON, the same scenario built from arrays (`urdf_scenario`) gives the
same answer, the regions at an instant equal `steadfast region --at`, the
scenario pickles with its URDF text, and bad input names its field."""

import copy
import math
import pickle

import numpy as np
import pytest

import steadfast as sf

ARM = "scenarios/urdf/arm/reach-and-lift.toml"
SNAKE = "scenarios/urdf/snake/lift-head.toml"

# reach-and-lift.toml's motion, as the arrays a user would pass.
ARM_MOTION = {
    "lift": {"q0": 0.0, "qf": 0.12, "t_f": 2.0},
    "shoulder_yaw": {"q0": 0.0, "qf": 0.5, "t_f": 2.0},
    "shoulder_pitch": {"q0": 1.1, "qf": -0.2, "t_f": 2.0},
    "elbow": {"q0": 1.2, "qf": 0.1, "t_f": 2.0},
}
ARM_ARGS = dict(mu=0.4, friction="pyramid:4", h=0.02, t_f=2.0, h_s=0.005,
                name="Arm on a box base: reach out and lift a payload")


@pytest.fixture(scope="module")
def arm_urdf(root):
    return (root / "scenarios/urdf/arm/box-arm.urdf").read_text()


def assert_motion_equals_cli(got, want):
    """`got` (a Motion) holds what `analyze --format json` printed."""
    for key in ["scenario", "friction", "mu", "h", "instants", "tolerance", "assessor", "executable", "joints"]:
        assert got.data[key] == want.get(key), key  # the CLI omits an unnamed scenario's name
    # A stance (contacts on named links) as the CLI reports it, else None.
    assert got.stance == want.get("stance")
    np.testing.assert_array_equal(got.contacts, np.array(want["contacts"]))
    steps = want["steps"]
    np.testing.assert_array_equal(got.t, [s["t"] for s in steps])
    for key in ["F_R", "M_O", "theta"]:
        np.testing.assert_array_equal(got.data[key], np.array([s[key] for s in steps]), err_msg=key)
    assert got.potential == [s["potential"] for s in steps]
    assert got.klass == [s["class"] for s in steps]
    assert got.guaranteed == [s["guaranteed"] for s in steps]
    pct = [math.nan if s["percentage"] is None else s["percentage"] for s in steps]
    np.testing.assert_array_equal(got.percentage, pct)
    assert [{k: i[k] for k in ("from", "to", "class")} for i in got.intervals] == want["intervals"]


LEGGED = ["scenarios/legged/quadruped-lift-foot.toml", "scenarios/legged/quadruped-step-1-shift.toml"]


@pytest.mark.parametrize("path", [ARM, SNAKE, "scenarios/urdf/icubes/case3.toml"] + LEGGED)
def test_urdf_scenario_file_equals_cli_json(cli, root, path):
    want = cli("analyze", path)
    sc = sf.load_scenario(str(root / path))
    assert sc.is_motion and sc.is_urdf
    got = sf.analyze(sc)
    assert_motion_equals_cli(got, want)
    assert got.joints == want["joints"] and got.theta.shape == (got.instants, len(got.joints))


def test_urdf_overrides_and_potential_only_equal_cli_json(cli, root):
    want = cli("analyze", SNAKE, "--step", "0.1", "--friction", "cone", "--potential-only")
    got = sf.analyze(str(root / SNAKE), step=0.1, friction="cone", potential_only=True)
    assert_motion_equals_cli(got, want)


def test_urdf_scenario_from_arrays_equals_the_file(cli, arm_urdf):
    """The arm's file rebuilt from its numbers: the same report, field for field."""
    want = cli("analyze", ARM)
    sc = sf.urdf_scenario(arm_urdf, motion=ARM_MOTION, **ARM_ARGS)
    assert sc.is_urdf and sc.urdf == arm_urdf
    assert_motion_equals_cli(sf.analyze(sc), want)
    # Numpy scalars and listed contacts (the base's bottom corners, as
    # "geometry" finds them) give the same loads.
    corners = np.array(want["contacts"])
    motion = {j: {k: np.float64(v) for k, v in m.items()} for j, m in ARM_MOTION.items()}
    listed = sf.urdf_scenario(arm_urdf, motion=motion, contacts=corners, **ARM_ARGS)
    m = listed.analyze(potential_only=True)
    np.testing.assert_array_equal(m["F_R"], np.array([s["F_R"] for s in want["steps"]]))
    np.testing.assert_array_equal(m["contacts"], corners)


def test_urdf_samples_from_one_array_equal_the_cli_csv_motion(cli, root, tmp_path, arm_urdf):
    """motion=(k, 1 + J) array with joints= is the scenario's CSV motion
    (header t, one column per joint; cubic) as the CLI reads it, and the
    (t, q) pairs per joint are the same samples."""
    names = ["lift", "shoulder_yaw", "shoulder_pitch", "elbow"]
    t = np.linspace(0.0, 1.5, 7)
    q = np.stack([0.1 * t, 0.3 * np.sin(t), 1.1 - 0.8 * t, 1.2 - 0.5 * t**2], axis=1)
    table = np.column_stack([t, q])
    (tmp_path / "box-arm.urdf").write_text(arm_urdf)
    rows = "\n".join(",".join(repr(float(x)) for x in r) for r in table)
    (tmp_path / "q.csv").write_text("t," + ",".join(names) + "\n" + rows + "\n")
    (tmp_path / "s.toml").write_text(
        'mu = 0.4\ncontacts = "geometry"\n[robot]\nurdf = "box-arm.urdf"\n'
        '[discretisation]\nh = 0.05\n[motion]\ncsv = "q.csv"\ninterpolation = "cubic"\n'
    )
    want = cli("analyze", str(tmp_path / "s.toml"), "--potential-only")
    one = sf.urdf_scenario(arm_urdf, motion=table, joints=names, mu=0.4, h=0.05)
    pairs = sf.urdf_scenario(arm_urdf, motion={n: (t, q[:, i]) for i, n in enumerate(names)}, mu=0.4, h=0.05)
    for sc in (one, pairs):
        assert_motion_equals_cli(sf.analyze(sc, potential_only=True), want)


def test_floating_base_and_stance_from_arrays_equal_the_file(cli, root):
    """The quadruped's first step (a moving base, `robot.base`, and a stance
    on four feet, `contacts = { links = [...] }`) from its CSV table as one
    array: fields the arguments do not name pass through to the library."""
    path = LEGGED[1]
    want = cli("analyze", path)
    folder = root / "scenarios/legged"
    names = (folder / "quadruped-step-1-shift.csv").read_text().splitlines()[0].split(",")[1:]
    table = np.loadtxt(folder / "quadruped-step-1-shift.csv", delimiter=",", skiprows=1)
    sc = sf.urdf_scenario(
        (folder / "quadruped.urdf").read_text(), motion=table, joints=names, mu=0.6, h=0.025,
        friction="pyramid:4", base_xyz=[0.0, 0.0, 0.298682683739], name=want["scenario"],
        contacts={"links": ["FR_foot", "FL_foot", "RR_foot", "RL_foot"]}, robot={"base": {"kind": "trajectory"}},
    )
    got = sf.analyze(sc)
    assert_motion_equals_cli(got, want)
    assert set(got.stance["links"]) == {"FR_foot", "FL_foot", "RR_foot", "RL_foot"}
    assert "base_x" in got.joints


def test_urdf_posture_and_passed_through_fields(arm_urdf):
    """posture= holds a joint (as the file's [robot.posture]); a field the
    arguments do not name (description) goes to the document as written, a
    table is merged into the one the arguments make (robot.gravity), and the
    library names a field it does not know."""
    held = dict(ARM_MOTION)
    del held["lift"]
    sc = sf.urdf_scenario(arm_urdf, motion=held, posture={"lift": 0.05}, description="held lift",
                          robot={"gravity": 9.80665}, **ARM_ARGS)
    m = sc.analyze(potential_only=True)
    lift = m["joints"].index("lift")
    np.testing.assert_array_equal(m["theta"][:, lift], 0.05)
    # The weight is m g with the g given through robot=, when nothing moves.
    still = sf.urdf_scenario(arm_urdf, motion={}, posture={"lift": 0, "shoulder_yaw": 0, "shoulder_pitch": 0,
                                                           "elbow": 0}, mu=0.4, n_d=2, t_f=1.0,
                             robot={"gravity": 9.80665})
    f = still.analyze(potential_only=True)["F_R"]
    total = 2.0 + 0.3 + 0.2 + 0.35 + 0.25 + 0.5
    np.testing.assert_allclose(f, [[0, 0, total * 9.80665]] * 3, rtol=1e-12, atol=1e-12)
    with pytest.raises(sf.InvalidInput) as e:
        sf.urdf_scenario(arm_urdf, motion=ARM_MOTION, colour="red", **ARM_ARGS)
    assert "colour" in e.value.reason
    with pytest.raises(sf.InvalidInput) as e:
        sf.urdf_scenario(arm_urdf, motion=ARM_MOTION, robot={"colour": "red"}, **ARM_ARGS)
    assert e.value.field.startswith("robot") and "colour" in e.value.reason


def test_urdf_regions_and_problem_equal_cli_json(cli, root):
    want = cli("region", ARM, "--at", "1.0", "--what", "guaranteed", "--margin", "0.02")
    sc = sf.load_scenario(str(root / ARM))
    assert sf.equilibrium_region(sc, at=1.0) == want["equilibrium"]
    assert sf.guaranteed_region(sc, at=1.0) == want["guaranteed"]
    assert sf.robust_region(sc, 0.02, at=1.0) == want["robust"]
    with pytest.raises(sf.InvalidInput) as e:
        sf.equilibrium_region(sc)
    assert e.value.field == "at"
    with pytest.raises(sf.InvalidInput) as e:
        sf.equilibrium_region(sc, at=3.0)
    assert e.value.field == "t"
    p = sc.problem()
    np.testing.assert_array_equal(p.points, np.array(cli("analyze", ARM, "--potential-only")["contacts"]))
    assert sc.problem("cone").friction == "cone"
    for refused in (sc.reaction, lambda: sf.check(sc)):
        with pytest.raises(sf.InvalidInput) as e:
            refused()
        assert e.value.field == "robot"


def test_urdf_scenario_pickles_with_its_urdf_text(root, arm_urdf):
    loaded = sf.load_scenario(str(root / SNAKE))
    built = sf.urdf_scenario(arm_urdf, motion=ARM_MOTION, **ARM_ARGS)
    for sc in (loaded, built):
        want = sc.analyze(potential_only=True)
        for proto in (2, pickle.HIGHEST_PROTOCOL):
            back = pickle.loads(pickle.dumps(sc, protocol=proto))
            assert back.is_urdf and back.urdf == sc.urdf and back.path == sc.path and back.name == sc.name
            got = back.analyze(potential_only=True)
            for key in ("t", "theta", "F_R", "M_O"):
                np.testing.assert_array_equal(got[key], want[key])
            assert got["joints"] == want["joints"]
        assert copy.deepcopy(sc).urdf == sc.urdf
        # The state without its URDF text is refused, naming what is missing.
        _, (state, path, _) = sc.__reduce__()
        with pytest.raises(sf.InvalidInput) as e:
            sf._native._scenario_from_state(state, path)
        assert e.value.field == "urdf"
    assert repr(built) == ("Scenario(path='<urdf_scenario>', name='Arm on a box base: reach out and lift a "
                           "payload', motion=True, urdf=True)")
    assert "urdf=" not in repr(sf.load_scenario(str(root / "scenarios/thesis/case2-1c1l.toml")))


def test_urdf_file_errors_name_their_field(root, tmp_path):
    (tmp_path / "s.toml").write_text(
        'mu = 0.4\ncontacts = "geometry"\n[robot]\nurdf = "missing.urdf"\n[discretisation]\nh = 0.1\n'
        "[motion.lift]\nkind = \"quintic\"\nq0 = 0\nqf = 1\nt_f = 1\n"
    )
    with pytest.raises(sf.InvalidInput) as e:
        sf.load_scenario(str(tmp_path / "s.toml"))
    assert e.value.field == "robot.urdf" and "missing.urdf" in e.value.reason


def err(urdf, **kw):
    args = dict(motion=ARM_MOTION, **ARM_ARGS)
    args.update(kw)
    with pytest.raises(sf.InvalidInput) as e:
        sf.urdf_scenario(urdf, **args)
    return e.value


def test_urdf_scenario_errors_name_their_field(arm_urdf):
    bad_name = dict(ARM_MOTION, wrist=ARM_MOTION["elbow"])
    e = err(arm_urdf, motion=bad_name)
    assert (e.field, e.reason) == ("motion.wrist", "is not a joint of the URDF robot")
    assert e.line is None and e.column is None
    assert err(arm_urdf, motion=dict(ARM_MOTION, gripper=ARM_MOTION["elbow"])).field == "motion.gripper"
    missing = {k: v for k, v in ARM_MOTION.items() if k != "elbow"}
    e = err(arm_urdf, motion=missing)
    assert e.field == "motion.elbow" and e.reason.startswith("missing")
    # A quintic without its end, with a non-finite or a text value.
    assert err(arm_urdf, motion=dict(ARM_MOTION, elbow={"q0": 0, "t_f": 1})).field.startswith("motion.elbow")
    assert err(arm_urdf, motion=dict(ARM_MOTION, elbow={"q0": 0, "qf": math.nan, "t_f": 1})).field == (
        "motion.elbow.qf")
    assert err(arm_urdf, motion=dict(ARM_MOTION, elbow={"q0": 0, "qf": "1", "t_f": 1})).field.startswith(
        "motion.elbow")
    # Shapes: a (t, q) pair of unequal lengths or not 1-d, a table with the
    # wrong number of columns, a motion that is neither.
    assert err(arm_urdf, motion=dict(ARM_MOTION, elbow=([0, 1, 2], [0, 1]))).field == "motion.elbow"
    assert err(arm_urdf, motion=dict(ARM_MOTION, elbow=(np.zeros((3, 2)), [0, 1, 2]))).field == "motion.elbow.t"
    assert err(arm_urdf, motion=dict(ARM_MOTION, elbow=0.3)).field == "motion.elbow"
    e = err(arm_urdf, motion=np.zeros((5, 4)), joints=["lift", "shoulder_yaw", "shoulder_pitch", "elbow"])
    assert e.field == "motion" and "(k, 5)" in e.reason
    assert err(arm_urdf, motion=np.zeros((5, 3)), joints=["lift", "lift"]).field == "joints"
    assert err(arm_urdf, motion=[1, 2, 3]).field == "motion"
    # Samples that go back in time: the library names the joint.
    assert err(arm_urdf, motion=dict(ARM_MOTION, elbow=([0, 2, 1], [0, 1, 2]))).field.startswith("motion.elbow")
    # The other fields, as the library names them.
    assert err(arm_urdf, mu=-1.0).field == "mu"
    assert err(arm_urdf, mu="0.4").field == "mu"
    assert err(arm_urdf, h=None).field == "discretisation"
    assert err(arm_urdf, h=-0.1).field == "discretisation.h"
    assert err(arm_urdf, friction="pyramid:2").field == "friction"
    assert err(arm_urdf, base_xyz=[0, 0]).field == "robot.base_xyz"
    assert err(arm_urdf, posture={"elbow": 0.1}).field == "robot.posture.elbow"
    assert err(arm_urdf, posture={"gripper": 0.1}).field == "robot.posture.gripper"
    assert err(arm_urdf, contacts="corners").field == "contacts"
    assert err(arm_urdf, contacts=np.zeros((4, 2))).field == "contacts"
    assert err(arm_urdf, gravity=math.inf).field == "robot.gravity"
    assert err("<robot name='r'><link name='a'/>", ).field.startswith("robot.urdf")
    assert err(b"<robot/>").field == "urdf"
