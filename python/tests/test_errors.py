"""Bad input raises steadfast.InvalidInput (a ValueError) naming the field."""

import math

import numpy as np
import pytest

import steadfast as sf

SQUARE = np.array([[0, 0, 0], [0.06, 0, 0], [0.06, 0.06, 0], [0, 0.06, 0]], dtype=float)


def field_of(fn, *args, **kwargs) -> str:
    with pytest.raises(sf.InvalidInput) as e:
        fn(*args, **kwargs)
    assert isinstance(e.value, ValueError)
    assert e.value.field in str(e.value)
    assert e.value.reason
    return e.value.field


def test_invalid_input_is_a_value_error():
    assert issubclass(sf.InvalidInput, ValueError)


def test_problem_errors_name_the_field():
    assert field_of(sf.Problem, np.zeros((0, 3))) == "contacts"  # no contact
    assert field_of(sf.Problem, SQUARE, mu=-0.1) == "mu"
    assert field_of(sf.Problem, SQUARE, mu=math.nan) == "mu"
    assert field_of(sf.Problem, SQUARE, mu=[0.3, 0.3]) == "mu"
    assert field_of(sf.Problem, SQUARE, mu=[0.3, 0.3, -1, 0.3]).startswith("contacts[2]")
    assert field_of(sf.Problem, SQUARE, friction="pyramid:3") == "friction"
    assert field_of(sf.Problem, SQUARE, friction="banana") == "friction"
    assert field_of(sf.Problem, SQUARE, normals=np.zeros((4, 3))).startswith("contacts[0]")
    assert field_of(sf.Problem, SQUARE, normals=np.ones((3, 3))) == "normals"
    assert field_of(sf.Problem, SQUARE, reference_point=[0, 0]) == "reference_point"
    bad = SQUARE.copy()
    bad[1, 2] = math.nan
    assert field_of(sf.Problem, bad).startswith("contacts[1]")


def test_load_errors_name_the_field():
    p = sf.Problem(SQUARE, mu=0.3)
    assert field_of(sf.check, p) == "reaction"
    assert field_of(sf.check, p, reaction=[0, 0, 1]) == "reaction"
    assert field_of(sf.check, p, reaction=[0, 0, math.inf, 0, 0, 0]) == "reaction.F_R[2]"
    assert field_of(sf.check, p, F_R=[0, 0, 1]) == "M_O"
    assert field_of(sf.check, p, reaction=[0] * 6, F_R=[0, 0, 1], M_O=[0, 0, 0]) == "reaction"
    assert field_of(sf.check, p, mass=1.0) == "center_of_mass"
    assert field_of(sf.check, p, mass=-1.0, center_of_mass=[0.03, 0.03, 0.03]) == "loads.mass"
    assert field_of(sf.ground_reaction, p, 1.0, [0, 0, 0], forces=[[1, 0, 0]]) == "force_points"
    assert field_of(sf.ground_reaction, p, 1.0, [0, 0, 0], forces=[[1, 0, 0]],
                    force_points=[[0, 0, 0], [1, 1, 1]]) == "force_points"
    assert field_of(sf.ground_reaction, p, 1.0, [0, 0, 0], gravity=[0, 0]) == "gravity"


def test_check_option_errors_name_the_field():
    p = sf.Problem(SQUARE, mu=0.3)
    r = [0, 0, 1, 0.03, -0.03, 0]
    assert field_of(sf.check, p, r, method="nope") == "method"
    assert field_of(sf.check, p, r, method="grid") == "hs"
    assert field_of(sf.check, p, r, sampler="nope") == "sampler"
    assert field_of(sf.check, p, r, cone_width=0) == "cone_width"
    assert field_of(sf.check, p, r, hs=-1.0) == "hs"
    assert field_of(sf.check, p, r, samples=0) == "samples"


def test_independent_contacts_are_numbered_from_1_as_in_the_cli():
    p = sf.Problem(SQUARE, mu=0.3)
    r = [0, 0, 1, 0.03, -0.03, 0]
    # n_c = 4: one independent contact, P1 … P4.
    assert field_of(sf.check, p, r, independent=[0]) == "independent"
    assert field_of(sf.check, p, r, independent=[5]) == "independent"
    assert field_of(sf.check, p, r, independent=[1, 2]) == "independent"
    a = sf.check(p, r, independent=[4])  # the thesis' F_z4, the default
    b = sf.check(p, r)
    assert a.percentage == b.percentage


def test_check_many_errors_name_the_field():
    p = sf.Problem(SQUARE, mu=0.3)
    assert field_of(sf.check_many, p, np.zeros((3, 5))) == "loads"
    assert field_of(sf.check_many, p, np.zeros(6)) == "loads"
    loads = np.zeros((4, 6))
    loads[2, 4] = math.nan
    assert field_of(sf.check_many, p, loads) == "loads[2].M_O[1]"


def test_scenario_errors_name_the_field(tmp_path, root):
    assert field_of(sf.load_scenario, str(tmp_path / "missing.toml")) == "path"
    bad = tmp_path / "bad.toml"
    bad.write_text('mu = 0.3\ncontacts = [{ position = [0, 0, 0], colour = "red" }]\n')
    assert field_of(sf.load_scenario, str(bad)).startswith("contacts[0]")
    neg = tmp_path / "neg.toml"
    neg.write_text(
        "mu = -0.3\ncontacts = [{ position = [0, 0, 0] }, { position = [1, 0, 0] }, { position = [0, 1, 0] }]\n"
        "[reaction]\nF_R = [0, 0, 1]\nM_O = [0, 0, 0]\n"
    )
    sc = sf.load_scenario(str(neg))
    assert field_of(sf.check, sc) == "mu"
    motion = sf.load_scenario(str(root / "scenarios/thesis/case2-1c1l.toml"))
    assert field_of(sf.check, motion) == "robot"
    assert field_of(sf.analyze, motion, step=-1.0).startswith("discretisation")
    static = sf.load_scenario(str(root / "scenarios/thesis/case1-torque.toml"))
    assert field_of(sf.analyze, static) == "robot"


def test_load_scenario_rejects_a_four_element_position(tmp_path, root):
    """The library's reader, the CLI's: a fixed-size array takes exactly its
    elements (TOML's own reader took [0, 0, 0, 9] as [0, 0, 0])."""
    text = "mu = 0.3\ncontacts = [{ position = [0, 0, 0, 9] }, { position = [1, 0, 0] }, { position = [0, 1, 0] }]\n" \
        "[reaction]\nF_R = [0, 0, 1]\nM_O = [0, 0, 0]\n"
    bad = tmp_path / "long.toml"
    bad.write_text(text)
    with pytest.raises(sf.InvalidInput) as e:
        sf.load_scenario(str(bad))
    assert e.value.field == "contacts[0].position"
    assert "too many elements (4)" in e.value.reason
    js = tmp_path / "long.json"
    js.write_text('{"mu": 0.3, "contacts": [{"position": [0, 0, 0, 9]}, {"position": [1, 0, 0]}, '
                  '{"position": [0, 1, 0]}], "reaction": {"F_R": [0, 0, 1], "M_O": [0, 0, 0]}}')
    assert field_of(sf.load_scenario, str(js)) == "contacts[0].position"
    motion = (root / "scenarios/thesis/case2-1c1l.toml").read_text()
    long_origin = tmp_path / "motion.toml"
    long_origin.write_text(motion.replace("origin = [0.03, 0.06, 0.03]", "origin = [0.03, 0.06, 0.03, 1]", 1))
    assert long_origin.read_text() != motion
    assert field_of(sf.load_scenario, str(long_origin)) == "robot.passive.origin"
    # The three-element form loads, with a byte-order mark in front too.
    ok = tmp_path / "ok.toml"
    ok.write_text("\ufeff" + text.replace("[0, 0, 0, 9]", "[0, 0, 0]"))
    assert len(sf.load_scenario(str(ok)).problem()) == 3


def test_load_scenario_refuses_text_over_16_mib(tmp_path):
    big = tmp_path / "big.toml"
    with open(big, "w") as f:
        f.write("mu = 0.3\n# " + "x" * (16 << 20) + "\n")
    with pytest.raises(sf.InvalidInput) as e:
        sf.load_scenario(str(big))
    assert e.value.field == "path"
    assert "16 MiB" in e.value.reason


def test_solver_outcomes_are_values_not_errors():
    """An unstable load is a verdict with a certificate, not an exception."""
    p = sf.Problem(SQUARE, mu=0.3)
    r = sf.check(p, reaction=[0, 0, -1, 0, 0, 0])
    assert r.verdict == "unstable"
    c = r.certificate
    assert c["direction"].shape == (6,) and c["load_value"] < 0


def test_work_limits_are_checked_before_allocating():
    assert field_of(sf.Problem, np.zeros((sf.MAX_CONTACTS + 1, 3))) == "points"
    assert field_of(sf.standard_instance, sf.MAX_CONTACTS + 1) == "contacts"
    assert field_of(sf.standard_instance, 3) == "contacts"
    # A broadcast view costs no memory but has MAX_LOADS + 1 rows.
    huge = np.broadcast_to(np.zeros(6), (sf.MAX_LOADS + 1, 6))
    assert field_of(sf.check_many, sf.standard_instance(4), huge) == "loads"


def test_query_many_errors_name_the_field():
    p = sf.Problem(SQUARE, mu=0.3)
    assert field_of(sf.query_many, p, np.zeros((3, 5))) == "loads"
    loads = np.zeros((4, 6))
    loads[1, 0] = math.inf
    assert field_of(sf.query_many, p, loads) == "loads[1].F_R[0]"


def test_point_and_line_supports_are_problems_too():
    # Two contacts, collinear ones, coincident ones: potential stability is
    # defined there (the moment about the line or the point must vanish).
    for pts in (SQUARE[:2], [[0, 0, 0], [1, 0, 0], [2, 0, 0]], np.zeros((4, 3))):
        sf.Problem(pts)


def test_load_scenario_reads_csv_samples_beside_the_file_and_refuses_a_plan(tmp_path, root):
    """The CLI's one document: a motion's `csv = "…"` is read relative to the
    scenario file (a bad row named by the CSV file), and a planning problem
    is refused by what marks it."""
    motion = (root / "scenarios/thesis/case2-1c1l.toml").read_text()
    block = 'kind = "quintic"\nq0 = 0.0\nqf = -1.5707963267948966\nt_f = 10.0\n'
    assert block in motion
    (tmp_path / "sub").mkdir()
    sampled = tmp_path / "sub" / "motion.toml"
    sampled.write_text(motion.replace(block, 'csv = "theta.csv"\ninterpolation = "linear"\n', 1))
    (tmp_path / "sub" / "theta.csv").write_text("t,q\n0,0\n5,-0.8\n10,-1.5707963267948966\n")
    got = sf.analyze(str(sampled), step=2.5, potential_only=True)
    np.testing.assert_allclose(got.t, [0.0, 2.5, 5.0, 7.5, 10.0])
    assert got.theta[2][0] == pytest.approx(-0.8)
    (tmp_path / "sub" / "theta.csv").write_text("t,q\n0,0\n5,oops\n")
    with pytest.raises(sf.InvalidInput) as e:
        sf.load_scenario(str(sampled))
    assert e.value.field.endswith("theta.csv") and "line 3" in e.value.reason
    plan = root / "scenarios/planning/3l3c-translate.toml"
    assert field_of(sf.load_scenario, str(plan)) == "start"
