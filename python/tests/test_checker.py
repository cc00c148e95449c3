"""The Checker bound to fixed contacts answers as query_many and check_many
do, for single loads and batches, on every path (face matrix, simplex)."""

import math
import threading

import numpy as np
import pytest

import steadfast as sf


def loads_near(w0, m, seed):
    rng = np.random.default_rng(seed)
    w = np.tile(w0, (m, 1))
    w[:, :2] += rng.normal(0, 0.8, (m, 2))
    w[:, 3:] += rng.normal(0, 0.04, (m, 3))
    return w


@pytest.mark.parametrize("n, friction", [(4, "pyramid:4"), (13, "pyramid:8"), (6, "outer:4"), (5, "cone")])
def test_checker_answers_as_the_batch_functions(n, friction):
    p = sf.standard_instance(n, friction)
    c = sf.Checker(p)
    assert c.path == ("edge-simplex" if friction == "cone" else "face-matrix")
    w = loads_near(sf.standard_load(), 400, seed=n)
    want = sf.query_many(p, w)
    assert want.any() and not want.all()
    assert [c(row) for row in w] == list(want)
    assert [c(list(row)) for row in w[:50]] == list(want[:50])
    assert [c(tuple(row)) for row in w[:50]] == list(want[:50])
    np.testing.assert_array_equal(c.many(w), want)
    # Past the batch threshold the library's screened batch answers.
    big = np.tile(w, (12, 1))
    np.testing.assert_array_equal(c.many(big), np.tile(want, 12))
    verdicts = [c.verdict(row) for row in w[:100]]
    np.testing.assert_array_equal([v.stable for v in verdicts], sf.check_many(p, w[:100]))
    for v, row in zip(verdicts, w[:100]):
        if v.stable:
            assert v.forces.shape == (n, 3)
            np.testing.assert_allclose(v.forces.sum(axis=0), row[:3], atol=1e-7)
        elif v.verdict == "unstable":
            assert v.certificate["load_value"] < 0


def test_checker_inputs_are_checked_naming_the_field():
    c = sf.Checker(sf.standard_instance(4))
    for bad, field in (([0, 0, 1], "wrench"), ("abcdef", "wrench"), (np.zeros(7), "wrench"),
                       ([0, 0, math.nan, 0, 0, 0], "wrench.F_R[2]"), ([0, 0, 1, 0, 0, math.inf], "wrench.M_O[2]")):
        with pytest.raises(sf.InvalidInput) as e:
            c(bad)
        assert e.value.field == field, (bad, e.value.field)
        with pytest.raises(sf.InvalidInput):
            c.verdict(bad)
    with pytest.raises(sf.InvalidInput) as e:
        c.many(np.zeros((3, 5)))
    assert e.value.field == "loads"
    w = np.zeros((3, 6))
    w[2, 4] = math.nan
    with pytest.raises(sf.InvalidInput) as e:
        c.many(w)
    assert e.value.field == "loads[2].M_O[1]"
    # Strided and float32 input give the same answers.
    w = loads_near(sf.standard_load(), 64, seed=3)
    wide = np.zeros((64, 12))
    wide[:, ::2] = w
    np.testing.assert_array_equal(c.many(wide[:, ::2]), c.many(w))
    assert c(wide[0, ::2]) == c(w[0])
    np.testing.assert_array_equal(c.many(w.astype(np.float32)), c.many(w.astype(np.float32).astype(float)))
    with pytest.raises(TypeError):
        sf.Checker("not a problem")


def test_checker_is_shared_by_threads():
    p = sf.standard_instance(13)
    c = sf.Checker(p)
    w = loads_near(sf.standard_load(), 3000, seed=9)
    want = sf.query_many(p, w)
    out = [None] * 4

    def run(k):
        out[k] = ([c(row) for row in w[k::4]], c.many(w), [c.verdict(row).stable for row in w[k:200:4]])

    threads = [threading.Thread(target=run, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for k, (single, batch, verdicts) in enumerate(out):
        assert single == list(want[k::4])
        np.testing.assert_array_equal(batch, want)
        assert verdicts == list(want[k:200:4])
