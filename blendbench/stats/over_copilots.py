"""Paired comparisons with the copilot's training run as the unit, episodes nested in it.

A copilot is one training run: another seed gives another copilot, and a condition can help with one and not
with the next. So a condition is compared with its baseline over K copilots (each flying the same episode seeds
with both): per copilot k, the paired differences d_k (condition minus baseline, episode by episode) give its
estimate D_k = mean(d_k) and the within-run variance v_k = var(d_k) / n_k. From these:

- **Random effects** (DerSimonian & Laird 1986): the between-run variance τ² from Cochran's Q, weights
  1 / (v_k + τ²), the pooled difference, and its 95% interval by Hartung & Knapp (2001): Student's t with K − 1
  degrees of freedom on a weighted spread of the D_k, which keeps its coverage with as few as five runs where the
  normal interval does not. `p_random` is the t-test that this interval inverts, so the two never disagree.
- **Heterogeneity**: τ (in the metric's units) and I² = (Q − (K − 1)) / Q, floored at 0 (Higgins & Thompson 2002):
  the share of the spread of the D_k beyond what the episodes' noise explains; and `heterogeneity`, the p of
  Cochran's Q test that every copilot has the same true difference (χ² with K − 1 degrees of freedom).
- **The stratified test**, episodes as the evidence, copilots as strata: for a rate, Cochran–Mantel–Haenszel over
  the matched pairs of every copilot (each pair its own 2×2 table, which reduces to (Σ b_k − Σ c_k)² / Σ (b_k + c_k)
  on the discordant pairs, χ² with 1 degree of freedom); for reward, a sign-flip permutation test of the mean of
  the D_k (each copilot weighing the same), every pair's sign flipped within its copilot.

A verdict (`judge_over_copilots`) is the statistic it sits beside: within a family the random-effects p-values are
Holm-corrected, each interval is drawn at Holm's level for its test, and the verdict is read from that interval, so
the two never disagree. The stratified test goes beside it, Holm-corrected in its own family: where the episodes
say a condition differs but the copilots disagree among themselves, it is significant and the verdict is still
"no difference", and τ and I² say why.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy import stats

from blendbench.stats.paired import holm, holm_alphas, random_signs, verdict

_FLOOR = 1e-12  # a within-run variance of 0 (every pair tied) would weigh a run infinitely


@dataclass(frozen=True)
class OverCopilots:
    difference: float  # the random-effects pooled difference, condition minus baseline
    ci_low: float
    ci_high: float
    p_random: float  # the Hartung-Knapp t-test of the pooled difference (inverts the interval)
    se: float  # Hartung-Knapp's standard error of the pooled difference (`interval` at any level)
    p_stratified: float  # CMH (rates) or the stratified sign-flip permutation (reward)
    tau: float  # the between-copilot standard deviation of the true differences
    i2: float  # the share of the spread of the per-copilot differences beyond the episodes' noise
    heterogeneity: float  # the p of Cochran's Q test that the copilots share one true difference
    copilots: int
    pairs: int


def random_effects(estimates: np.ndarray, variances: np.ndarray) -> tuple[float, float, float, float, float, float, float, float]:
    """DerSimonian-Laird pooling with Hartung-Knapp's 95% interval: (pooled, low, high, p, se, tau, I², p of Cochran's Q)."""
    k = len(estimates)
    w = 1.0 / variances
    fixed = float(np.sum(w * estimates) / np.sum(w))
    q = float(np.sum(w * (estimates - fixed) ** 2))
    c = float(np.sum(w) - np.sum(w**2) / np.sum(w))
    tau2 = max(0.0, (q - (k - 1)) / c) if c > 0 else 0.0
    w_star = 1.0 / (variances + tau2)
    pooled = float(np.sum(w_star * estimates) / np.sum(w_star))
    spread = float(np.sum(w_star * (estimates - pooled) ** 2) / ((k - 1) * np.sum(w_star)))
    se = np.sqrt(max(spread, _FLOOR))
    t = stats.t.ppf(0.975, k - 1)
    p = float(2 * stats.t.sf(abs(pooled) / se, k - 1))
    i2 = max(0.0, (q - (k - 1)) / q) if q > 0 else 0.0
    return pooled, pooled - t * se, pooled + t * se, p, float(se), float(np.sqrt(tau2)), i2, float(stats.chi2.sf(q, k - 1))


def cmh_matched_pairs(pairs: Sequence[tuple[np.ndarray, np.ndarray]]) -> float:
    """The CMH test's p over every copilot's matched 0/1 pairs (x, y): McNemar's statistic on the pooled discordant pairs."""
    b = sum(int(np.sum((x == 1) & (y == 0))) for x, y in pairs)
    c = sum(int(np.sum((x == 0) & (y == 1))) for x, y in pairs)
    return 1.0 if b + c == 0 else float(stats.chi2.sf((b - c) ** 2 / (b + c), 1))


def stratified_sign_flip(differences: Sequence[np.ndarray], seed: int = 0, resamples: int = 10_000) -> float:
    """Two-sided p of the mean over copilots of their mean paired difference, each pair's sign flipped at random in its
    copilot (copilot k's signs drawn from seed + k: independent across copilots, shared with `paired.sign_flip_p`'s)."""
    observed = np.mean([d.mean() for d in differences])
    flipped = np.mean([random_signs(len(d), resamples, seed + k) @ d / len(d) for k, d in enumerate(differences)], axis=0)
    return float((1 + np.sum(np.abs(flipped) >= abs(observed) - 1e-12)) / (resamples + 1))


def over_copilots(pairs: Sequence[tuple[np.ndarray, np.ndarray]], rate: bool, seed: int = 0, resamples: int = 10_000) -> OverCopilots:
    """Compare a condition (x) with its baseline (y) over copilots: `pairs` holds each copilot's matched values (x_k, y_k)."""
    if len(pairs) < 2:
        raise ValueError(f"a comparison over copilots needs at least 2 copilots, got {len(pairs)}")
    differences = [x - y for x, y in pairs]
    estimates = np.array([d.mean() for d in differences])
    variances = np.array([max(d.var(ddof=1) / len(d), _FLOOR) if len(d) > 1 else _FLOOR for d in differences])
    pooled, low, high, p_random, se, tau, i2, p_q = random_effects(estimates, variances)
    p_stratified = cmh_matched_pairs(pairs) if rate else stratified_sign_flip(differences, seed, resamples)
    return OverCopilots(pooled, low, high, p_random, se, p_stratified, tau, i2, p_q, len(pairs), sum(len(d) for d in differences))


def interval(result: OverCopilots, level: float = 0.05) -> tuple[float, float]:
    """The random-effects interval at `level` (1 − `level` coverage): Hartung-Knapp's, Student's t with K − 1 degrees of freedom."""
    half = float(stats.t.ppf(1 - level / 2, result.copilots - 1)) * result.se
    return result.difference - half, result.difference + half


@dataclass(frozen=True)
class JudgedOverCopilots:
    result: OverCopilots
    p_holm: float  # the random-effects test's p after Holm's correction within the family
    p_stratified_holm: float  # the stratified test's p after Holm's correction within the family
    ci_low: float  # the random-effects interval at Holm's level for this test
    ci_high: float
    verdict: str  # 'better', 'worse' or 'no difference', read from that interval


def judge_over_copilots(results: Sequence[OverCopilots], higher_is_better: bool, alpha: float = 0.05) -> list[JudgedOverCopilots]:
    """One family's comparisons over copilots, Holm-corrected, each with its interval at Holm's level and the verdict it gives."""
    p_random = [r.p_random for r in results]
    judged = []
    for result, p_holm, p_strat, level in zip(results, holm(p_random), holm([r.p_stratified for r in results]), holm_alphas(p_random, alpha)):
        low, high = interval(result, level)
        sided = p_holm if (low > 0 or high < 0) else 1.0
        judged.append(JudgedOverCopilots(result, p_holm, p_strat, low, high, verdict(result.difference, sided, higher_is_better, alpha)))
    return judged
