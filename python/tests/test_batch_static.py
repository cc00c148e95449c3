"""margin_many, mu_min_many and percentage_many give, row for row, the
numbers check() reports for each load alone."""

import math

import numpy as np
import pytest

import steadfast as sf


def loads(m, seed):
    rng = np.random.default_rng(seed)
    w = np.tile(sf.standard_load(), (m, 1))
    w[:, :2] += rng.normal(0, 0.8, (m, 2))
    w[:, 3:] += rng.normal(0, 0.03, (m, 3))
    w[0] = [0, 0, -1, 0, 0, 0]  # pulled up: no μ holds it, PS = 0
    return w


@pytest.mark.parametrize("n", [4, 5])
def test_batch_numbers_equal_checks(n):
    p = sf.standard_instance(n)
    w = loads(12, seed=n)
    reports = [sf.check(p, reaction=row) for row in w]
    margins = sf.margin_many(p, w)
    mus = sf.mu_min_many(p, w)
    pss = sf.percentage_many(p, w)
    for r, m, mu, ps in zip(reports, margins, mus, pss):
        assert m == r.margin
        assert (mu == r.mu_min) or (r.mu_min is None and math.isinf(mu))
        assert ps == r.percentage
    assert (margins > 0).any() and (margins < 0).any()
    assert math.isinf(mus[0]) and pss[0] == 0.0
    assert len(set(pss)) > 1
    if n == 5:  # n_z = 2: partial stability occurs (n_z = 1 here gives 0 or 100 %)
        assert ((pss > 0) & (pss < 100)).any()


def test_batch_numbers_with_options_and_invalid_rows():
    p = sf.standard_instance(5)
    w = loads(6, seed=2)
    mc = sf.percentage_many(p, w, method="monte-carlo", samples=2000, seed=3)
    for row, ps in zip(w, mc):
        assert ps == sf.check(p, reaction=row, method="monte-carlo", samples=2000, seed=3).percentage
    w[2, 1] = math.nan
    with pytest.raises(sf.InvalidInput) as e:
        sf.margin_many(p, w)
    assert e.value.field == "loads[2].F_R[1]"
    for fn in (sf.margin_many, sf.mu_min_many, sf.percentage_many):
        got = fn(p, w, on_invalid="unknown")
        assert isinstance(got, np.ma.MaskedArray)
        assert list(got.mask) == [i == 2 for i in range(6)] and math.isnan(got.data[2])
    with pytest.raises(sf.InvalidInput) as e:
        sf.percentage_many(sf.Problem([[0, 0, 0], [1, 0, 0], [0, 1, 0]]), w)
    assert e.value.field == "contacts"
    with pytest.raises(sf.InvalidInput) as e:
        sf.percentage_many(p, w, method="banana")
    assert e.value.field == "method"
