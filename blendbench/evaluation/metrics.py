"""The paper's per-episode metrics, and their summaries over a condition's episodes.

| metric | per episode |
|---|---|
| `reward` | the episode's return |
| `time_per_episode_s` | steps / 50 (the env's FPS) |
| `crash_rate`, `success_rate`, `pad_rate` | 1 if the episode crashed / came to rest / came to rest between the flags |
| `delta_actions_per_min` | changes of the executed action, per minute of flight |
| `copilot_share` | fraction of steps whose executed action is the copilot's proposal as chosen by the arbitrator (for Aβ the coin's choice, whether or not the two agreed) |
| `agreement` | fraction of steps on which pilot and copilot proposed the same action |

A condition's value of each metric is the mean over its episodes, with the
standard deviation across episodes and a 95% percentile-bootstrap interval of the mean.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from blendbench.arbitrators import COPILOT, SOURCES
from blendbench.evaluation.episode import Episode

METRICS = (
    "reward",
    "time_per_episode_s",
    "crash_rate",
    "success_rate",
    "pad_rate",
    "delta_actions_per_min",
    "copilot_share",
    "agreement",
)
_COPILOT = SOURCES.index(COPILOT)


def episode_metrics(ep: Episode) -> dict[str, float]:
    changes = int(np.count_nonzero(np.diff(ep.executed_actions)))
    return {
        "reward": ep.total_reward,
        "time_per_episode_s": ep.duration_s,
        "crash_rate": float(ep.outcome == "crash"),
        "success_rate": float(ep.outcome == "success"),
        "pad_rate": float(ep.on_pad),
        "delta_actions_per_min": changes / (ep.duration_s / 60.0),
        "copilot_share": float(np.mean(ep.sources == _COPILOT)),
        "agreement": float(np.mean(ep.pilot_actions == ep.copilot_actions)),
    }


@dataclass(frozen=True)
class Summary:
    mean: float
    std: float
    ci_low: float
    ci_high: float


def summarize(values: Sequence[float], rng: np.random.Generator, resamples: int = 10_000) -> Summary:
    """Mean, sample standard deviation and 95% bootstrap interval of the mean."""
    x = np.asarray(values, dtype=np.float64)
    std = float(x.std(ddof=1)) if len(x) > 1 else 0.0
    means = x[rng.integers(0, len(x), size=(resamples, len(x)))].mean(axis=1)
    low, high = np.percentile(means, [2.5, 97.5])
    return Summary(float(x.mean()), std, float(low), float(high))


def summarize_episodes(episodes: Sequence[Episode], seed: int, resamples: int = 10_000) -> dict[str, Summary]:
    """Every metric's summary; `seed` fixes the bootstrap."""
    per_episode = [episode_metrics(ep) for ep in episodes]
    rng = np.random.default_rng(seed)
    return {m: summarize([e[m] for e in per_episode], rng, resamples) for m in METRICS}
