"""Failure patterns: enumeration, rank test, projections, conditioning, exclusion, guard."""

from math import comb

import numpy as np
import pytest

from runtime import patterns as pt


def _E(nm=6, n_c=3, seed=0):
    return np.random.default_rng(seed).normal(size=(nm, n_c))


def test_enumeration_counts_and_order():
    pats = pt.enumerate_patterns(6, 3)
    assert len(pats) == 42 == sum(comb(6, k) for k in range(4)) == pt.count_patterns(6, 3)
    assert pats[0] == ()
    assert len(set(pats)) == len(pats)
    sizes = [len(p) for p in pats]
    assert sizes == sorted(sizes)
    assert all(list(p) == sorted(p) for p in pats)
    assert len(pt.enumerate_patterns(12, 6)) == 2510


def test_enumeration_rejects_bad_bound():
    with pytest.raises(pt.PatternError):
        pt.enumerate_patterns(6, 7)


def test_masks():
    h = pt.pattern_masks([(), (0, 5), (2,)], 6)
    np.testing.assert_array_equal(h, [[1] * 6, [0, 1, 1, 1, 1, 0], [1, 1, 0, 1, 1, 1]])
    with pytest.raises(pt.PatternError):
        pt.pattern_masks([(6,)], 6)
    with pytest.raises(pt.PatternError):
        pt.pattern_masks([(1, 1)], 6)


def test_projection_is_a_right_inverse_and_zero_on_failed_rows():
    E = _E()
    pats = pt.enumerate_patterns(6, 3)
    h = pt.pattern_masks(pats, 6)
    P, cond, guarded = pt.projections(E, h)
    assert not guarded.any()
    for k, pat in enumerate(pats):
        Ebar = h[k][:, None] * E
        np.testing.assert_allclose(Ebar.T @ P[k], np.eye(3), atol=1e-10)
        np.testing.assert_array_equal(P[k][list(pat)], 0.0)
        s = np.linalg.svd(Ebar, compute_uv=False)
        assert cond[k] == pytest.approx((s[0] / s[-1]) ** 2, rel=1e-8)


def test_rank_test_and_user_pattern_error():
    E = _E()
    E[3:] = 0.0          # arm 2 contributes nothing: failing all of arm 1 leaves rank 0
    h = pt.pattern_masks([(), (0, 1, 2), (5, 4), (0, 4)], 6)
    np.testing.assert_array_equal(pt.rank_ok(E, h), [True, False, True, False])
    assert np.isinf(pt.gram_condition(E, h)[1])
    assert pt.check_pattern(E, [5, 3]) == (3, 5)
    with pytest.raises(pt.PatternError, match=r"\(0, 1, 2\).*rank"):
        pt.check_pattern(E, (2, 1, 0), "scenario failures")
    with pytest.raises(pt.PatternError, match="at least"):
        pt.check_pattern(_E(), (0, 1, 2, 3))


def test_select_excludes_ill_conditioned_patterns_with_their_worst_condition():
    E = _E(seed=3)
    bad = E.copy()
    bad[5] = bad[4] * (1.0 + 1e-4)        # with 0..3 failed, rows 4 and 5 nearly parallel
    kept, excluded = pt.select_patterns([E, bad], 3, 1e4)
    excl = dict(excluded)
    assert kept[0] == ()
    assert set(kept).isdisjoint(excl)
    assert len(kept) + len(excl) == 42
    h = pt.pattern_masks(list(excl), 6)
    worst = np.maximum(pt.gram_condition(E, h), pt.gram_condition(bad, h))
    np.testing.assert_allclose([excl[p] for p in excl], worst)
    assert all(c > 1e4 for c in excl.values())
    hk = pt.pattern_masks(kept, 6)
    assert np.all(np.maximum(pt.gram_condition(E, hk), pt.gram_condition(bad, hk)) <= 1e4)


def test_select_checks_given_patterns():
    E = _E()
    kept, _ = pt.select_patterns([E], 3, 1e9, patterns=[(1,), ()])
    assert kept == [(), (1,)]
    with pytest.raises(pt.PatternError, match="no-failure"):
        pt.select_patterns([E], 3, 1e9, patterns=[(1,)])


def test_guard_caps_the_condition_and_is_exact_within_the_bound():
    E = _E(seed=5)
    h = pt.pattern_masks(pt.enumerate_patterns(6, 3), 6)
    _, cond, _ = pt.projections(E, h)
    cmax = float(np.median(cond))
    P, cond2, guarded = pt.projections(E, h, cmax)
    np.testing.assert_array_equal(cond2, cond)
    np.testing.assert_array_equal(guarded, cond > cmax)
    Pex, _, _ = pt.projections(E, h)
    for k in range(len(h)):
        Ebar = h[k][:, None] * E
        if guarded[k]:
            # damped: Ēᵀ P = Gram (Gram + mu I)^-1 has condition number exactly cond_max
            ev = np.linalg.eigvals(Ebar.T @ P[k]).real
            assert np.all(ev > 0) and np.all(ev <= 1 + 1e-12)
            A = np.linalg.inv(Ebar.T @ P[k]) @ (Ebar.T @ Ebar)
            assert np.linalg.cond(A) == pytest.approx(cmax, rel=1e-6)
            assert np.linalg.norm(P[k]) < np.linalg.norm(Pex[k])
        else:
            np.testing.assert_allclose(P[k], Pex[k], atol=1e-12)
