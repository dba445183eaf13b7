"""Aggregates over copilot training runs, after Agarwal et al. (2021, "Deep RL at the edge of the statistical precipice").

Scores are arrays shaped (runs, tasks): a run is one copilot training seed, a
task one simulated pilot, a score a condition's mean over its episodes with that
copilot and pilot. Written here on numpy and scipy, not with Google's `rliable`:
rliable needs `arch`, and arch 7.2 does not import under pandas 3 (which
blendbench's pinned stack installs), so using it would pin pandas < 3 for the
whole project. The estimators are rliable's:

- `iqm`: the interquartile mean, the mean of the middle 50% of all run × task scores
  (`scipy.stats.trim_mean(·, 0.25)` over the flattened array).
- `stratified_bootstrap`: a 95% percentile interval of any aggregate, resampling
  runs with replacement within each task (the task's runs stay that task's).
- `probability_of_improvement`: P(X > Y) per task over all pairs of runs (ties
  count 1/2; the Mann–Whitney U statistic over m·n), averaged over tasks.
- `performance_profile`: the fraction of run × task scores above each threshold τ.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np


def iqm(scores: np.ndarray) -> float:
    """The interquartile mean of every score in `scores` (runs, tasks): `scipy.stats.trim_mean(·, 0.25)`'s computation,
    written out (the same numbers without scipy's argument checks, which cost the bootstrap most of its time)."""
    flat = np.asarray(scores, dtype=np.float64).ravel()
    low = int(0.25 * len(flat))
    high = len(flat) - low
    return float(np.mean(np.partition(flat, (low, high - 1))[low:high]))


def stratified_bootstrap(aggregate: Callable[..., float], *scores: np.ndarray, resamples: int = 2000, seed: int = 0) -> tuple[float, float]:
    """The 95% percentile interval of `aggregate(*scores)`, each (runs, tasks) array's runs resampled within each task."""
    rng = np.random.default_rng(seed)
    values = []
    for _ in range(resamples):
        drawn = []
        for s in scores:
            runs, tasks = s.shape
            picks = rng.integers(0, runs, size=(runs, tasks))
            drawn.append(np.take_along_axis(s, picks, axis=0))
        values.append(aggregate(*drawn))
    low, high = np.percentile(values, [2.5, 97.5])
    return float(low), float(high)


def probability_of_improvement(x: np.ndarray, y: np.ndarray) -> float:
    """P(X > Y): for each task, the chance a run of X scores above a run of Y (ties half), averaged over tasks."""
    a, b = x.T[:, :, None], y.T[:, None, :]  # (tasks, runs of x, runs of y)
    return float(np.mean(np.mean((a > b) + 0.5 * (a == b), axis=(1, 2))))  # sums of halves: exact in any order


def performance_profile(scores: np.ndarray, thresholds: Sequence[float]) -> np.ndarray:
    """The fraction of `scores` (all runs and tasks) strictly above each threshold."""
    flat = np.asarray(scores, dtype=np.float64).ravel()
    return np.array([float(np.mean(flat > t)) for t in thresholds])
