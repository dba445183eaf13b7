"""Paired comparisons of two conditions flown on the same episode seeds.

Every condition of a run flies the same episode seeds (`seeding.py`), so episode
i of a condition and of its baseline meet the same terrain, pad and push: the
comparison is of pairs. Reward: the mean paired difference, its 95% paired
bootstrap interval (the pairs resampled) and the Wilcoxon signed-rank test's p.
Rates: the difference of the paired proportions, Newcombe's (1998, method 10)
Wilson-based interval for paired proportions (never of width 0), and McNemar's
exact test (a binomial test on the discordant pairs). Holm's step-down
correction (`holm`) is applied within each family of tests by the caller.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy import stats

from blendbench.stats.intervals import seeded_bootstrap_mean, wilson

# The paired CSV's metrics: its name, the per-episode metric, whether it is a 0/1 rate, and whether higher is better.
METRICS = (("reward", "reward", False, True), ("success", "success_rate", True, True),
           ("on_pad", "pad_rate", True, True), ("crash", "crash_rate", True, False))


@dataclass(frozen=True)
class PairedTest:
    difference: float  # condition minus baseline
    ci_low: float
    ci_high: float
    p_value: float
    pairs: int


def pair_up(condition: Sequence[Mapping[str, Any]], baseline: Sequence[Mapping[str, Any]], metric: str) -> tuple[np.ndarray, np.ndarray]:
    """The two conditions' values of `metric` on the scored episodes they share, matched on (seed, episode seed)."""
    base = {(r["seed"], r["episode_seed"]): float(r[metric]) for r in baseline if r["scored"]}
    pairs = [(float(r[metric]), base[key]) for r in condition if r["scored"] and (key := (r["seed"], r["episode_seed"])) in base]
    x, y = zip(*pairs) if pairs else ((), ())
    return np.array(x), np.array(y)


def paired_reward(x: np.ndarray, y: np.ndarray, seed: int = 0, resamples: int = 10_000) -> PairedTest:
    """Mean of x - y, its paired bootstrap interval (seeded by `seed`), and the two-sided Wilcoxon signed-rank p (1 if every pair ties)."""
    d = x - y
    low, high = seeded_bootstrap_mean(d, seed, resamples)
    p = 1.0 if not np.any(d) else float(stats.wilcoxon(d).pvalue)
    return PairedTest(float(d.mean()), low, high, p, len(d))


def mcnemar_exact(x: np.ndarray, y: np.ndarray) -> float:
    """McNemar's exact two-sided p for paired 0/1 outcomes: the discordant pairs against a fair coin (1 if none)."""
    b, c = int(np.sum((x == 1) & (y == 0))), int(np.sum((x == 0) & (y == 1)))
    return 1.0 if b + c == 0 else float(stats.binomtest(b, b + c, 0.5).pvalue)


def newcombe_paired(x: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    """Newcombe's hybrid score interval (method 10) of p_x - p_y for paired 0/1 outcomes."""
    n = len(x)
    a, b = int(np.sum((x == 1) & (y == 1))), int(np.sum((x == 1) & (y == 0)))
    c, d = int(np.sum((x == 0) & (y == 1))), int(np.sum((x == 0) & (y == 0)))
    p1, p2 = (a + b) / n, (a + c) / n
    l1, u1 = wilson(a + b, n)
    l2, u2 = wilson(a + c, n)
    denominator = math.sqrt((a + b) * (c + d) * (a + c) * (b + d))
    numerator = max(a * d - b * c - n / 2, 0.0) if a * d > b * c else a * d - b * c
    phi = numerator / denominator if denominator else 0.0
    below = math.sqrt(max((p1 - l1) ** 2 - 2 * phi * (p1 - l1) * (u2 - p2) + (u2 - p2) ** 2, 0.0))
    above = math.sqrt(max((u1 - p1) ** 2 - 2 * phi * (u1 - p1) * (p2 - l2) + (p2 - l2) ** 2, 0.0))
    return max(-1.0, p1 - p2 - below), min(1.0, p1 - p2 + above)


def paired_rate(x: np.ndarray, y: np.ndarray) -> PairedTest:
    """p_x - p_y for paired 0/1 outcomes, Newcombe's interval, McNemar's exact p."""
    low, high = newcombe_paired(x, y)
    return PairedTest(float(x.mean() - y.mean()), low, high, mcnemar_exact(x, y), len(x))


def holm(p_values: Sequence[float]) -> list[float]:
    """Holm's step-down adjusted p-values, in the order given (each at most 1, never below the one before it in rank)."""
    order = sorted(range(len(p_values)), key=lambda i: p_values[i])
    adjusted, running = [0.0] * len(p_values), 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (len(p_values) - rank) * p_values[i]))
        adjusted[i] = running
    return adjusted


def verdict(difference: float, p_holm: float, higher_is_better: bool, level: float = 0.05) -> str:
    """'better', 'worse' or 'no difference' at `level` after Holm's correction."""
    if p_holm >= level or difference == 0:
        return "no difference"
    return "better" if (difference > 0) == higher_is_better else "worse"
