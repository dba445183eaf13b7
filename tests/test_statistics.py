"""Intervals, paired tests and the across-copilot estimators, checked against scipy and hand-worked values."""

import numpy as np
import pytest
from scipy import stats

from blendbench.stats.across_copilots import iqm, performance_profile, probability_of_improvement, stratified_bootstrap
from blendbench.stats.intervals import seeded_bootstrap_mean, wilson
from blendbench.stats.paired import (PairedTest, holm, holm_alphas, judge, mcnemar_exact, newcombe_p, newcombe_paired, paired_rate,
                                     paired_reward, sign_flip_p, verdict)


def test_wilson_matches_the_textbook_and_is_never_of_width_zero():
    assert wilson(0, 10) == pytest.approx((0.0, 0.27753), abs=1e-5)  # 0 of 10: the upper bound z²/(n + z²)
    low, high = wilson(10, 10)
    assert high == pytest.approx(1.0) and low == pytest.approx(0.72247, abs=1e-5)
    assert wilson(81, 263) == pytest.approx((0.2553, 0.3662), abs=1e-4)  # Newcombe 1998, Table I
    assert all(wilson(k, n)[1] - wilson(k, n)[0] > 0 for n in (1, 2, 30, 300) for k in range(n + 1))


def test_wilson_ends_are_exact_zeros_and_ones():
    """0 of 100 read 3.46945e-18 in the published CSVs: the formula's rounding, not a bound."""
    assert all(wilson(0, n)[0] == 0.0 and wilson(n, n)[1] == 1.0 for n in range(1, 1001))


def test_the_paired_reward_test_is_of_the_mean_with_wilcoxon_beside():
    rng = np.random.default_rng(3)
    y = rng.normal(0, 10, 40)
    x = y + rng.normal(2, 3, 40)
    test = paired_reward(x, y, 0, 2000)
    assert test.difference == pytest.approx(np.mean(x - y)) and test.pairs == 40 and test.test == "sign_flip_mean"
    assert test.other_p == ("p_wilcoxon", pytest.approx(stats.wilcoxon(x - y).pvalue))
    assert test.interval(0.05) == seeded_bootstrap_mean(x - y, 0, 2000)
    low, high = test.interval(0.05)
    wide_low, wide_high = test.interval(0.005)
    assert wide_low < low < test.difference < high < wide_high
    assert paired_reward(y, y, 0, 10).p_value == 1.0 and paired_reward(y, y, 0, 10).other_p == ("p_wilcoxon", 1.0)


def test_sign_flip_p_matches_the_exact_enumeration_of_every_sign_pattern():
    d = np.array([3.0, -1.0, 2.5, 0.5, -0.2, 1.7, 2.2, -0.9, 1.1, 0.4])
    patterns = np.array([[1 - 2 * ((k >> i) & 1) for i in range(len(d))] for k in range(2 ** len(d))])
    exact = np.mean(np.abs(patterns @ d) >= abs(d.sum()) - 1e-9)
    assert sign_flip_p(d, 0, 40_000) == pytest.approx(exact, abs=0.005)
    assert sign_flip_p(d, 0, 40_000) == sign_flip_p(d, 0, 40_000)  # seeded
    assert sign_flip_p(np.zeros(5)) == 1.0 and sign_flip_p(np.full(30, 2.0), 0, 999) == pytest.approx(1 / 1000)


def test_mcnemar_exact_is_the_binomial_test_of_the_discordant_pairs():
    x = np.array([1] * 10 + [1] * 7 + [0] * 2 + [0] * 11)  # 10 both, 7 only x, 2 only y, 11 neither
    y = np.array([1] * 10 + [0] * 7 + [1] * 2 + [0] * 11)
    assert mcnemar_exact(x, y) == pytest.approx(stats.binomtest(7, 9, 0.5).pvalue) == pytest.approx(0.1796875)
    assert mcnemar_exact(x, x) == 1.0
    test = paired_rate(x, y)
    low, high = test.interval(0.05)
    assert test.difference == pytest.approx(5 / 30) and low < test.difference < high and test.other_p[0] == "p_mcnemar"


def test_newcombe_paired_interval_matches_his_example_and_is_never_of_width_zero():
    ones = np.ones(50)
    low, high = newcombe_paired(ones, ones)
    assert low < 0 < high  # both always 1: the difference 0, an interval of width > 0
    x = np.array([1] * 12 + [1] * 5 + [0] * 2 + [0] * 21)  # 12 concordant 1s, 5 x-only, 2 y-only, 21 concordant 0s
    y = np.array([1] * 12 + [0] * 5 + [1] * 2 + [0] * 21)
    low, high = newcombe_paired(x, y)
    assert low < 3 / 40 < high and -1 <= low and high <= 1


def test_newcombes_p_is_the_level_at_which_its_interval_reaches_zero():
    x = np.array([1] * 12 + [1] * 9 + [0] * 2 + [0] * 17)
    y = np.array([1] * 12 + [0] * 9 + [1] * 2 + [0] * 17)
    p = newcombe_p(x, y)
    assert 0 < p < 0.2 and newcombe_paired(x, y, p)[0] == pytest.approx(0.0, abs=1e-9)
    assert newcombe_paired(x, y, p * 1.01)[0] > 0 > newcombe_paired(x, y, p * 0.99)[0]  # excludes 0 exactly where p < alpha
    assert newcombe_p(x, x) == 1.0 and paired_rate(x, y).p_value == p


def test_holm_step_down_its_levels_and_the_verdict():
    assert holm([0.01, 0.04, 0.03, 0.5]) == pytest.approx([0.04, 0.09, 0.09, 0.5])
    assert holm([0.9, 0.8]) == pytest.approx([1.0, 1.0])  # 2 × 0.8 caps at 1, and the larger p cannot be adjusted below it
    # Holm rejects only 0.01 (at 0.05/4); it stops at 0.03 (rank 1, 0.05/3), the level of every test it keeps
    assert holm_alphas([0.01, 0.04, 0.03, 0.5]) == pytest.approx([0.0125, 0.05 / 3, 0.05 / 3, 0.05 / 3])
    assert verdict(5.0, 0.01, True) == "better" and verdict(0.1, 0.01, False) == "worse" and verdict(5.0, 0.2, True) == "no difference"


def _test(difference, p, interval):
    return PairedTest(difference, p, 100, lambda alpha: interval, "given", ("p_other", 1.0))


def test_a_verdict_needs_both_holms_p_and_its_interval_on_that_side_of_zero():
    judged = judge([_test(2.0, 0.001, (0.5, 3.5)), _test(1.0, 0.001, (-0.1, 2.0)), _test(-1.0, 0.3, (-2.0, -0.2))], True)
    assert [j.verdict for j in judged] == ["better", "no difference", "no difference"]
    assert [j.alpha for j in judged] == pytest.approx([0.05 / 3, 0.05 / 2, 0.05 / 1])
    assert judge([_test(-2.0, 0.001, (-3.0, -1.0))], False)[0].verdict == "better"  # lower is better: a fall in crashes
    rng = np.random.default_rng(0)
    y = rng.integers(0, 2, 300)
    rates = [paired_rate(np.where(rng.random(300) < q, 1, y), y) for q in (0.0, 0.05, 0.1, 0.2, 0.3)]
    for j in judge(rates, True):  # an interval that its test inverts: the verdict is exactly where the interval excludes 0
        assert (j.verdict != "no difference") == (j.ci_low > 0 or j.ci_high < 0) == (j.p_holm < 0.05)


def test_iqm_probability_of_improvement_profiles_and_the_stratified_bootstrap():
    scores = np.arange(1.0, 9.0).reshape(4, 2)  # 4 runs, 2 tasks
    assert iqm(scores) == pytest.approx(stats.trim_mean(np.arange(1.0, 9.0), 0.25)) == pytest.approx(4.5)
    assert probability_of_improvement(scores + 100, scores) == 1.0 and probability_of_improvement(scores, scores) == 0.5
    assert list(performance_profile(scores, [0, 4, 8])) == [1.0, 0.5, 0.0]
    low, high = stratified_bootstrap(iqm, scores, resamples=300)
    assert low <= iqm(scores) <= high and stratified_bootstrap(iqm, scores, resamples=300) == (low, high)
    constant_task = np.array([[1.0, 5.0], [1.0, 5.0]])
    assert stratified_bootstrap(lambda s: float(s[:, 0].mean()), constant_task, resamples=50) == (1.0, 1.0)  # runs stay in their task
