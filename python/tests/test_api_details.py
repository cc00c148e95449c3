"""The package's surface: version, signatures, reprs, number checks,
per-row handling of invalid loads in batches, TOML error locations."""

import inspect
import math
import re
from importlib import metadata

import numpy as np
import pytest

import steadfast as sf

SQUARE = np.array([[0, 0, 0], [0.06, 0, 0], [0.06, 0.06, 0], [0, 0.06, 0]], dtype=float)


def test_version_is_the_distributions():
    assert re.fullmatch(r"\d+\.\d+\.\d+.*", sf.__version__)
    assert metadata.version("steadfast-stability") == sf.__version__


@pytest.mark.parametrize("mu", ["0.5", b"0.5", True, np.bool_(True), 1 + 0j, None, [0.3] * 3])
def test_mu_must_be_numbers(mu):
    with pytest.raises(sf.InvalidInput) as e:
        sf.Problem(SQUARE, mu=mu)
    assert e.value.field == "mu"


def test_mu_accepts_numpy_and_python_numbers():
    for mu in (0.5, 1, np.float32(0.5), np.int64(1), np.array(0.5)):
        assert sf.Problem(SQUARE, mu=mu).mu[0] == float(mu)


def test_signatures_are_meaningful():
    params = list(inspect.signature(sf.Problem).parameters)
    assert params == ["points", "normals", "mu", "friction", "reference_point", "tangents"]
    assert list(inspect.signature(sf.Checker).parameters) == ["problem"]
    assert "wrench" in inspect.signature(sf.Checker.verdict).parameters
    for fn in (sf.check, sf.check_many, sf.query_many, sf.loads_from_com, sf.analyze):
        assert fn.__doc__ and "Parameters" in fn.__doc__ and "Returns" in fn.__doc__, fn.__name__


def test_scenario_repr_is_python(root, tmp_path):
    sc = sf.load_scenario(str(root / "scenarios/thesis/case1-torque.toml"))
    r = repr(sc)
    assert "Some(" not in r and r.startswith("Scenario(path='") and "motion=False" in r
    assert f"name={sc.name!r}" in r
    anon = tmp_path / "anon.toml"
    anon.write_text("mu = 0.3\ncontacts = [{ position = [0, 0, 0] }, { position = [1, 0, 0] }, "
                    "{ position = [0, 1, 0] }]\n[reaction]\nF_R = [0, 0, 1]\nM_O = [0, 0, 0]\n")
    assert "name=None" in repr(sf.load_scenario(str(anon)))


def test_toml_errors_carry_line_and_column(tmp_path):
    syntax = tmp_path / "syntax.toml"
    syntax.write_text("mu = 0.3\ncontacts = [{ position = [1, 0 0] }]\n")
    with pytest.raises(sf.InvalidInput) as e:
        sf.load_scenario(str(syntax))
    assert (e.value.line, e.value.column) == (2, 30)  # the token before the missing comma
    assert "line 2, column 30" in e.value.reason
    typed = tmp_path / "typed.toml"
    typed.write_text("mu = 0.3\ncontacts = [{ position = [0, 0, 0] }, { position = [1, 0, 0] }, "
                     "{ position = [0, 1, 0] }]\n[reaction]\nF_R = [0, 0, \"x\"]\nM_O = [0, 0, 0]\n")
    with pytest.raises(sf.InvalidInput) as e:
        sf.load_scenario(str(typed))
    assert e.value.field == "reaction.F_R[2]" and e.value.line == 4
    # Errors not about a file have no location.
    with pytest.raises(sf.InvalidInput) as e:
        sf.Problem(SQUARE, mu=-1.0)
    assert e.value.line is None and e.value.column is None


def bad_batch():
    w = np.tile(sf.standard_load(), (10, 1))
    w[1:, 2] *= np.linspace(0.2, 3, 9)
    w[3, 2] = -5.0  # pulled up: unstable, a valid row
    w[5, 0] = math.nan
    w[8, 4] = math.inf
    return w


@pytest.mark.parametrize("fn", ["check_many", "query_many", "checker"])
def test_on_invalid_unknown_masks_rows_instead_of_raising(fn):
    p = sf.standard_instance(4)
    run = {"check_many": lambda w, **k: sf.check_many(p, w, **k),
           "query_many": lambda w, **k: sf.query_many(p, w, **k),
           "checker": lambda w, **k: sf.Checker(p).many(w, **k)}[fn]
    w = bad_batch()
    with pytest.raises(sf.InvalidInput) as e:
        run(w)
    assert e.value.field == "loads[5].F_R[0]"
    with pytest.raises(sf.InvalidInput) as e:
        run(w, on_invalid="raise")
    assert e.value.field == "loads[5].F_R[0]"
    got = run(w, on_invalid="unknown")
    assert isinstance(got, np.ma.MaskedArray) and got.dtype == np.bool_
    np.testing.assert_array_equal(got.mask, [i in (5, 8) for i in range(10)])
    assert not got.data[5] and not got.data[8]
    valid = np.delete(w, [5, 8], axis=0)
    np.testing.assert_array_equal(np.delete(got.data, [5, 8]), sf.query_many(p, valid))
    assert not got.data[3] and got.data[0]
    with pytest.raises(sf.InvalidInput) as e:
        run(w, on_invalid="skip")
    assert e.value.field == "on_invalid"


def test_on_invalid_unknown_with_detail_gives_unknown_verdicts():
    p = sf.standard_instance(4)
    stable, verdicts = sf.check_many(p, bad_batch(), detail=True, on_invalid="unknown")
    assert [v.verdict for v in verdicts][5] == "unknown" and "loads[5].F_R[0]" in verdicts[5].reason
    assert verdicts[8].verdict == "unknown" and "loads[8].M_O[1]" in verdicts[8].reason
    assert verdicts[3].verdict == "unstable" and verdicts[0].verdict == "stable"
    assert list(stable.mask) == [v.reason is not None and "invalid" in v.reason for v in verdicts]
