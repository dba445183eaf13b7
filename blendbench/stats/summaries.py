"""A metric's summary over a condition's episodes: mean, sample sd, and the 95% interval of the mean.

The metric names are `METRICS` (defined per episode in `evaluation/metrics.py`);
the 0/1 ones (`RATES`) get Wilson's interval, the others the percentile bootstrap.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from blendbench.stats.intervals import bootstrap_mean, wilson
from blendbench.tasks import METRICS

RATES = ("crash_rate", "success_rate", "pad_rate", "timeout_rate", "hover_rate")  # 0/1 per episode: Wilson intervals


@dataclass(frozen=True)
class Summary:
    mean: float
    std: float
    ci_low: float
    ci_high: float


def summarize(values: Sequence[float], rng: np.random.Generator, resamples: int = 10_000, rate: bool = False) -> Summary:
    """Mean, sample standard deviation and 95% interval of the mean (Wilson's for a 0/1 `rate`, else the bootstrap's)."""
    x = np.asarray(values, dtype=np.float64)
    std = float(x.std(ddof=1)) if len(x) > 1 else 0.0
    low, high = wilson(int(round(x.sum())), len(x)) if rate else bootstrap_mean(x, rng, resamples)
    return Summary(float(x.mean()), std, low, high)


def summarize_metrics(per_episode: Mapping[str, Sequence[float]], seed: int, resamples: int = 10_000) -> dict[str, Summary]:
    """Every metric's summary from its per-episode values (`{metric: values}`); `seed` fixes the bootstrap."""
    rng = np.random.default_rng(seed)
    return {m: summarize(per_episode[m], rng, resamples, rate=m in RATES) for m in METRICS}
