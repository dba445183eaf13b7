"""Intervals, paired tests and the across-copilot estimators, checked against scipy and hand-worked values."""

import numpy as np
import pytest
from scipy import stats

from blendbench.stats.across_copilots import iqm, performance_profile, probability_of_improvement, stratified_bootstrap
from blendbench.stats.intervals import wilson
from blendbench.stats.paired import holm, mcnemar_exact, newcombe_paired, paired_rate, paired_reward, verdict


def test_wilson_matches_the_textbook_and_is_never_of_width_zero():
    assert wilson(0, 10) == pytest.approx((0.0, 0.27753), abs=1e-5)  # 0 of 10: the upper bound z²/(n + z²)
    low, high = wilson(10, 10)
    assert high == pytest.approx(1.0) and low == pytest.approx(0.72247, abs=1e-5)
    assert wilson(81, 263) == pytest.approx((0.2553, 0.3662), abs=1e-4)  # Newcombe 1998, Table I
    assert all(wilson(k, n)[1] - wilson(k, n)[0] > 0 for n in (1, 2, 30, 300) for k in range(n + 1))


def test_wilson_ends_are_exact_zeros_and_ones():
    """0 of 100 read 3.46945e-18 in the published CSVs: the formula's rounding, not a bound."""
    assert all(wilson(0, n)[0] == 0.0 and wilson(n, n)[1] == 1.0 for n in range(1, 1001))


def test_wilcoxon_and_the_paired_bootstrap_on_known_data():
    rng = np.random.default_rng(3)
    y = rng.normal(0, 10, 40)
    x = y + rng.normal(2, 3, 40)
    test = paired_reward(x, y, 0, 2000)
    assert test.difference == pytest.approx(np.mean(x - y)) and test.pairs == 40
    assert test.p_value == pytest.approx(stats.wilcoxon(x - y).pvalue)
    assert test.ci_low < test.difference < test.ci_high
    assert paired_reward(y, y, 0, 10).p_value == 1.0


def test_mcnemar_exact_is_the_binomial_test_of_the_discordant_pairs():
    x = np.array([1] * 10 + [1] * 7 + [0] * 2 + [0] * 11)  # 10 both, 7 only x, 2 only y, 11 neither
    y = np.array([1] * 10 + [0] * 7 + [1] * 2 + [0] * 11)
    assert mcnemar_exact(x, y) == pytest.approx(stats.binomtest(7, 9, 0.5).pvalue) == pytest.approx(0.1796875)
    assert mcnemar_exact(x, x) == 1.0
    test = paired_rate(x, y)
    assert test.difference == pytest.approx(5 / 30) and test.ci_low < test.difference < test.ci_high


def test_newcombe_paired_interval_matches_his_example_and_is_never_of_width_zero():
    ones = np.ones(50)
    low, high = newcombe_paired(ones, ones)
    assert low < 0 < high  # both always 1: the difference 0, an interval of width > 0
    x = np.array([1] * 12 + [1] * 5 + [0] * 2 + [0] * 21)  # 12 concordant 1s, 5 x-only, 2 y-only, 21 concordant 0s
    y = np.array([1] * 12 + [0] * 5 + [1] * 2 + [0] * 21)
    low, high = newcombe_paired(x, y)
    assert low < 3 / 40 < high and -1 <= low and high <= 1


def test_holm_step_down_and_the_verdict():
    assert holm([0.01, 0.04, 0.03, 0.5]) == pytest.approx([0.04, 0.09, 0.09, 0.5])
    assert holm([0.9, 0.8]) == pytest.approx([1.0, 1.0])  # 2 × 0.8 caps at 1, and the larger p cannot be adjusted below it
    assert verdict(5.0, 0.01, True) == "better" and verdict(0.1, 0.01, False) == "worse" and verdict(5.0, 0.2, True) == "no difference"


def test_iqm_probability_of_improvement_profiles_and_the_stratified_bootstrap():
    scores = np.arange(1.0, 9.0).reshape(4, 2)  # 4 runs, 2 tasks
    assert iqm(scores) == pytest.approx(stats.trim_mean(np.arange(1.0, 9.0), 0.25)) == pytest.approx(4.5)
    assert probability_of_improvement(scores + 100, scores) == 1.0 and probability_of_improvement(scores, scores) == 0.5
    assert list(performance_profile(scores, [0, 4, 8])) == [1.0, 0.5, 0.0]
    low, high = stratified_bootstrap(iqm, scores, resamples=300)
    assert low <= iqm(scores) <= high and stratified_bootstrap(iqm, scores, resamples=300) == (low, high)
    constant_task = np.array([[1.0, 5.0], [1.0, 5.0]])
    assert stratified_bootstrap(lambda s: float(s[:, 0].mean()), constant_task, resamples=50) == (1.0, 1.0)  # runs stay in their task
