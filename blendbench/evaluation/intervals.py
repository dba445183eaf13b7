"""95% intervals: Wilson score intervals for rates, the percentile bootstrap for continuous metrics.

Rates use Wilson's score interval rather than Clopper–Pearson's: its coverage
stays close to 95% across the whole range, where Clopper–Pearson's exact interval
is conservative (wider than it needs to be, coverage above 95%), and, unlike the
bootstrap or the normal approximation, it never has width 0, even at 0 or n
successes (Brown, Cai & DasGupta 2001, "Interval estimation for a binomial proportion").
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

Z95 = 1.959963984540054  # the standard normal's 97.5% quantile


def wilson(successes: int, n: int, z: float = Z95) -> tuple[float, float]:
    """The Wilson score interval of a proportion `successes / n` (n >= 1): always inside [0, 1], never of width 0."""
    p = successes / n
    denominator = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denominator
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denominator
    return max(0.0, centre - half), min(1.0, centre + half)


def bootstrap_mean(values: Sequence[float], rng: np.random.Generator, resamples: int = 10_000) -> tuple[float, float]:
    """The 95% percentile-bootstrap interval of the mean of `values`."""
    x = np.asarray(values, dtype=np.float64)
    means = x[rng.integers(0, len(x), size=(resamples, len(x)))].mean(axis=1)
    low, high = np.percentile(means, [2.5, 97.5])
    return float(low), float(high)
