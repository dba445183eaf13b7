"""The comparison over copilot training runs (stats/over_copilots.py), held to its definitions and to simulation."""

import itertools

import numpy as np
import pytest
from scipy import stats

from blendbench.stats.over_copilots import cmh_matched_pairs, interval, judge_over_copilots, over_copilots, random_effects, stratified_sign_flip


def test_copilots_that_agree_pool_to_their_common_difference_with_no_heterogeneity():
    pooled, low, high, p, _, tau, i2, p_q = random_effects(np.array([2.0, 2.0, 2.0, 2.0, 2.0]), np.full(5, 0.01))
    assert pooled == pytest.approx(2.0) and tau == 0.0 and i2 == 0.0 and p_q == 1.0
    assert low < 2.0 < high and p < 0.001


def test_copilots_that_disagree_give_a_wide_interval_a_high_i2_and_no_verdict():
    rng = np.random.default_rng(0)
    pairs = []
    for shift in (12.0, -10.0, 11.0, -9.0, 10.0):  # helps with three copilots, hurts with two
        y = rng.normal(0, 1, 100)
        pairs.append((y + shift + rng.normal(0, 1, 100), y))
    result = over_copilots(pairs, rate=False)
    assert result.i2 > 0.95 and result.tau > 5 and result.heterogeneity < 1e-6
    assert result.ci_low < 0 < result.ci_high
    assert result.p_stratified < 0.01  # the episodes alone would call it better ...
    assert judge_over_copilots([result], higher_is_better=True)[0].verdict == "no difference"  # ... the copilots do not


def test_a_difference_every_copilot_shows_is_a_verdict():
    rng = np.random.default_rng(1)
    pairs = [(y + 5 + rng.normal(0, 2, 100), y) for y in (rng.normal(0, 10, 100) for _ in range(5))]
    result = over_copilots(pairs, rate=False)
    assert result.ci_low > 0 and result.p_random < 0.01 and result.p_stratified < 0.01
    assert judge_over_copilots([result], higher_is_better=True)[0].verdict == "better"
    assert judge_over_copilots([result], higher_is_better=False)[0].verdict == "worse"


def test_each_verdict_is_the_interval_at_holms_level_beside_it():
    rng = np.random.default_rng(4)
    results = [over_copilots([(y + shift + rng.normal(0, 2, 100), y) for y in (rng.normal(0, 10, 100) for _ in range(5))], rate=False)
               for shift in (0.0, 0.6, 1.2, 5.0)]
    judged = judge_over_copilots(results, higher_is_better=True)
    assert interval(results[0]) == pytest.approx((results[0].ci_low, results[0].ci_high))  # the 95% one at level 0.05
    assert [j.verdict for j in judged][-1] == "better" and judged[0].verdict == "no difference"
    for j in judged:
        assert (j.verdict != "no difference") == (j.ci_low > 0 or j.ci_high < 0) == (j.p_holm < 0.05)
        assert j.ci_high - j.ci_low >= j.result.ci_high - j.result.ci_low - 1e-12  # Holm's level is never looser than 95%


def cmh_by_definition(pairs):
    """The Cochran-Mantel-Haenszel statistic with every matched pair its own 2x2 stratum (condition x outcome)."""
    a_minus_expected, variance = 0.0, 0.0
    for x, y in pairs:
        for xi, yi in zip(x, y):
            successes = xi + yi  # the stratum's margins: 2 subjects, `successes` of them 1
            a_minus_expected += xi - successes / 2
            variance += successes * (2 - successes) / (4 * 1)  # n1 n2 m1 m2 / (N^2 (N - 1)) with N = 2
    return a_minus_expected**2 / variance


def test_cmh_over_matched_pairs_is_its_textbook_definition():
    rng = np.random.default_rng(2)
    pairs = [(rng.integers(0, 2, 60), rng.integers(0, 2, 60)) for _ in range(5)]
    assert cmh_matched_pairs(pairs) == pytest.approx(stats.chi2.sf(cmh_by_definition(pairs), 1))
    assert cmh_matched_pairs([(np.ones(5), np.ones(5))]) == 1.0  # no discordant pair: no evidence


def test_the_stratified_sign_flip_matches_full_enumeration():
    differences = [np.array([1.0, 2.0, -0.5]), np.array([0.5, 1.5, 3.0])]
    observed = np.mean([d.mean() for d in differences])
    flat = np.concatenate(differences)
    extreme = 0
    for signs in itertools.product((-1.0, 1.0), repeat=len(flat)):
        s = np.array(signs) * flat
        extreme += abs(np.mean([s[:3].mean(), s[3:].mean()])) >= abs(observed) - 1e-12
    exact = extreme / 2 ** len(flat)
    assert stratified_sign_flip(differences, seed=0, resamples=200_000) == pytest.approx(exact, abs=0.01)


def test_the_random_effects_interval_covers_the_truth_with_five_copilots():
    rng = np.random.default_rng(3)
    covered, trials = 0, 400
    for _ in range(trials):
        true = 3.0 + rng.normal(0, 2.0, 5)  # tau = 2 between copilots
        estimates = true + rng.normal(0, 1.0, 5)
        _, low, high, *_ = random_effects(estimates, np.full(5, 1.0))
        covered += low <= 3.0 <= high
    assert 0.91 <= covered / trials <= 0.99


def test_one_copilot_is_refused():
    with pytest.raises(ValueError, match="at least 2 copilots"):
        over_copilots([(np.ones(3), np.zeros(3))], rate=True)
