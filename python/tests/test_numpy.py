"""numpy input: float32, integers, non-contiguous and wrong-shaped arrays."""

import numpy as np
import pytest

import steadfast as sf

SQUARE = np.array([[0, 0, 0], [0.06, 0, 0], [0.06, 0.06, 0], [0, 0.06, 0]], dtype=float)


def loads(m: int, seed: int = 1) -> np.ndarray:
    """m loads (F_R, M_O about O = the first contact), about half of them stable."""
    rng = np.random.default_rng(seed)
    w = np.zeros((m, 6))
    fz = rng.uniform(0.5, 2.0, m)
    w[:, 2] = fz
    w[:, 0:2] = rng.uniform(-0.3, 0.3, (m, 2)) * fz[:, None]
    mc = rng.uniform(-0.035, 0.035, (m, 3)) * fz[:, None]  # about the centre
    mc[:, 2] *= 0.1
    w[:, 3:] = mc + np.cross(np.array([0.03, 0.03, 0.0]), w[:, :3])
    return w


def test_float32_and_integer_inputs_are_converted_to_float64():
    p64 = sf.Problem(SQUARE, mu=0.3)
    p32 = sf.Problem(SQUARE.astype(np.float32), mu=np.float32(0.3))
    pint = sf.Problem((SQUARE * 100).astype(np.int64), mu=0.3)
    np.testing.assert_array_equal(p32.points, SQUARE.astype(np.float32).astype(np.float64))
    np.testing.assert_array_equal(pint.points, SQUARE * 100)
    w = loads(200)
    w32 = w.astype(np.float32)
    np.testing.assert_array_equal(sf.check_many(p64, w32), sf.check_many(p64, w32.astype(np.float64)))
    assert p32.mu.dtype == np.float64


def test_non_contiguous_inputs_give_the_same_answers():
    p = sf.Problem(SQUARE, mu=0.3)
    w = loads(300)
    fortran = np.asfortranarray(w)
    wide = np.zeros((300, 12))
    wide[:, ::2] = w
    strided = wide[:, ::2]
    assert not strided.flags.c_contiguous and not fortran.flags.c_contiguous
    want = sf.check_many(p, w)
    np.testing.assert_array_equal(sf.check_many(p, fortran), want)
    np.testing.assert_array_equal(sf.check_many(p, strided), want)
    np.testing.assert_array_equal(sf.check_many(p, w[::-1])[::-1], want)
    pts = np.zeros((4, 6))
    pts[:, ::2] = SQUARE
    q = sf.Problem(pts[:, ::2], mu=0.3)
    np.testing.assert_array_equal(q.points, SQUARE)


@pytest.mark.parametrize(
    "arr, field",
    [
        (np.zeros((4, 2)), "points"),
        (np.zeros(12), "points"),
        (np.zeros((4, 3), dtype=complex), "points"),
        (np.zeros((4, 3), dtype=bool), "points"),
        (np.array(["a", "b", "c"]), "points"),
    ],
)
def test_wrong_shapes_and_dtypes_are_rejected_naming_the_field(arr, field):
    with pytest.raises(sf.InvalidInput) as e:
        sf.Problem(arr, mu=0.3)
    assert e.value.field == field


def test_ragged_lists_are_rejected():
    with pytest.raises(sf.InvalidInput) as e:
        sf.Problem([[0, 0, 0], [1, 0]], mu=0.3)
    assert e.value.field == "points"


def test_check_many_output_is_a_bool_array_with_detail_on_demand():
    p = sf.Problem(SQUARE, mu=0.3)
    w = loads(100)
    w[0] = [0, 0, -1, 0, 0, 0]  # pulled up: unstable
    stable = sf.check_many(p, w)
    assert stable.dtype == np.bool_ and stable.shape == (100,)
    s2, detail = sf.check_many(p, w, detail=True)
    np.testing.assert_array_equal(s2, stable)
    assert len(detail) == 100
    assert detail[0].verdict == "unstable" and detail[0].certificate["load_value"] < 0
    for v, s, row in zip(detail, stable, w):
        assert v.stable == s
        if v.stable:
            f = v.forces
            assert f.shape == (4, 3)
            # The witness balances the load (eq. 4.2) about O = the first contact.
            np.testing.assert_allclose(f.sum(axis=0), row[:3], atol=1e-7)
            mom = np.cross(SQUARE - SQUARE[0], f).sum(axis=0)
            np.testing.assert_allclose(mom, row[3:], atol=1e-7)
        # Each batch verdict agrees with the single-load check.
        assert sf.potential(p, row).verdict == v.verdict
    assert stable.any() and not stable.all()


def test_empty_batch():
    p = sf.Problem(SQUARE, mu=0.3)
    out = sf.check_many(p, np.zeros((0, 6)))
    assert out.shape == (0,) and out.dtype == np.bool_


def test_loads_from_mass_and_com_match_eq_4_1():
    p = sf.Problem(SQUARE, mu=0.3, reference_point=[0, 0, 0])
    r = sf.ground_reaction(p, 2.0, [0.03, 0.03, 0.05], forces=[[1.0, 0, 0]],
                           force_points=[[0.03, 0.03, 0.1]], moments=[[0, 0, 0.01]])
    g = 9.80665
    want_f = -np.array([1.0, 0, -2 * g])
    m = np.cross([0.03, 0.03, 0.05], [0, 0, -2 * g]) + np.cross([0.03, 0.03, 0.1], [1.0, 0, 0]) + [0, 0, 0.01]
    np.testing.assert_allclose(r[:3], want_f, rtol=1e-15)
    np.testing.assert_allclose(r[3:], -m, rtol=1e-15, atol=1e-18)
    rep = sf.check(p, mass=2.0, center_of_mass=[0.03, 0.03, 0.05], forces=[[1.0, 0, 0]],
                   force_points=[[0.03, 0.03, 0.1]], moments=[[0, 0, 0.01]])
    np.testing.assert_array_equal(rep.reaction, r)
    assert rep.data == sf.check(p, F_R=r[:3], M_O=r[3:]).data


def test_query_many_agrees_with_check_many_on_every_load():
    """The fast batch answer (no evidence) is the verdict of the evidence-
    carrying batch on every load, C- or Fortran-ordered."""
    for mu in (0.3, 0.05, 1.0):
        p = sf.Problem(SQUARE, mu=mu)
        w = loads(5000, seed=7)
        fast = sf.query_many(p, w)
        assert fast.dtype == np.bool_ and fast.shape == (5000,)
        np.testing.assert_array_equal(fast, sf.check_many(p, w))
        strided = np.asfortranarray(w)
        np.testing.assert_array_equal(sf.query_many(p, strided), fast)
        assert fast.any() and not fast.all()
    assert sf.query_many(sf.Problem(SQUARE, mu=0.3), np.zeros((0, 6))).shape == (0,)
