"""Pooling a condition's per-seed leaderboard rows into one estimate over all its episodes.

Each row holds one seed's mean and standard deviation over n episodes. Pooled, the
mean is the mean over all episodes, the standard deviation is that of all
episodes together (within-seed plus between-seed spread), and the interval is the
normal-approximation 95% interval of the pooled mean, clipped to [0, 1] for rates.
(The per-seed rows keep their own bootstrap intervals.)
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from blendbench.evaluation.leaderboard import KEY_COLUMNS

RATES = {"crash_rate", "success_rate", "pad_rate", "copilot_share", "agreement"}


@dataclass(frozen=True)
class Pooled:
    mean: float
    std: float
    ci_low: float
    ci_high: float
    episodes: int
    seeds: tuple[str, ...]


def _mean_and_std_columns(metric: str) -> tuple[str, str]:
    return ("reward_mean", "reward_std") if metric == "reward" else (metric, f"{metric}_std")


def pool(rows: Sequence[dict[str, str]], metric: str) -> Pooled:
    """The pooled estimate of `metric` over the episodes of `rows` (one row per seed)."""
    mean_col, std_col = _mean_and_std_columns(metric)
    n = [int(r["episodes"]) if not r.get("last_n") else int(r["last_n"]) for r in rows]
    m = [float(r[mean_col]) for r in rows]
    s = [float(r[std_col]) for r in rows]
    total = sum(n)
    mean = sum(ni * mi for ni, mi in zip(n, m)) / total
    within = sum((ni - 1) * si**2 for ni, si in zip(n, s))
    between = sum(ni * (mi - mean) ** 2 for ni, mi in zip(n, m))
    std = math.sqrt((within + between) / (total - 1)) if total > 1 else 0.0
    half = 1.96 * std / math.sqrt(total)
    low, high = mean - half, mean + half
    if metric in RATES:
        low, high = max(low, 0.0), min(high, 1.0)
    return Pooled(mean, std, low, high, total, tuple(r["seed"] for r in rows))


def group_conditions(rows: Iterable[dict[str, str]]) -> dict[tuple[str, ...], list[dict[str, str]]]:
    """Rows by condition (every key column but the seed)."""
    keys = tuple(k for k in KEY_COLUMNS if k != "seed")
    groups: dict[tuple[str, ...], list[dict[str, str]]] = {}
    for row in rows:
        groups.setdefault(tuple(row.get(k, "") for k in keys), []).append(row)
    return groups
