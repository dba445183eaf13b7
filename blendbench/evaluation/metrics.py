"""The paper's per-episode metrics, and their summaries over a condition's episodes.

| metric | per episode |
|---|---|
| `reward` | the episode's return |
| `time_per_episode_s` | steps / 50 (the env's FPS) |
| `crash_rate`, `success_rate`, `pad_rate` | 1 if the episode crashed / succeeded (the lander: came to rest; the reacher: reached the target) / came to rest between the flags (0 on the reacher) |
| `timeout_rate` | 1 if the episode reached `max_steps` without crashing or coming to rest |
| `hover_rate` | 1 if it timed out with the lander between the flags (over the pad, not resting) |
| `delta_actions_per_min` | changes of the executed action, per minute of flight (continuous: of the engines it fires) |
| `copilot_share` | fraction of steps whose executed action is the copilot's proposal as chosen by the arbitrator (for Aβ the coin's choice, whether or not the two agreed) |
| `agreement` | fraction of steps on which pilot and copilot proposed the same action (continuous: commands that fire the same engines, `actions.engine_pattern`) |

A condition's value of each metric is the mean over its episodes, with the
standard deviation across episodes and a 95% interval of the mean: Wilson's
score interval for the rates (`RATES`), the percentile bootstrap for the others
(`stats/intervals.py`, `stats/summaries.py`). Summaries are computed from per-episode records (`records.py`),
so the leaderboard, the pooled tables and `blendbench-publish --render-only` agree.
"""

from __future__ import annotations

from collections.abc import Sequence
import numpy as np

from blendbench.actions import engine_pattern
from blendbench.arbitrators import COPILOT, SOURCES
from blendbench.evaluation.episode import Episode
from blendbench.stats.summaries import METRICS, RATES, Summary, summarize, summarize_metrics

_COPILOT = SOURCES.index(COPILOT)


def hovering_over_pad(ep: Episode) -> bool:
    """Whether `ep` timed out with the lander's x between the flags (normalised x: states[:, 0], as `pad_bounds`)."""
    low, high = ep.pad_bounds
    return ep.outcome == "timeout" and low <= float(ep.states[-1][0]) <= high


def episode_metrics(ep: Episode) -> dict[str, float]:
    changes = int(np.count_nonzero(np.diff(engine_pattern(ep.executed_actions))))
    return {
        "reward": ep.total_reward,
        "time_per_episode_s": ep.duration_s,
        "crash_rate": float(ep.outcome == "crash"),
        "success_rate": float(ep.outcome == "success"),
        "pad_rate": float(ep.on_pad),
        "timeout_rate": float(ep.outcome == "timeout"),
        "hover_rate": float(hovering_over_pad(ep)),
        "delta_actions_per_min": changes / (ep.duration_s / 60.0),
        "copilot_share": float(np.mean(ep.sources == _COPILOT)),
        "agreement": float(np.mean(engine_pattern(ep.pilot_actions) == engine_pattern(ep.copilot_actions))),
    }


def summarize_episodes(episodes: Sequence[Episode], seed: int, resamples: int = 10_000) -> dict[str, Summary]:
    """Every metric's summary over `episodes`; `seed` fixes the bootstrap."""
    per_episode = [episode_metrics(ep) for ep in episodes]
    return summarize_metrics({m: [e[m] for e in per_episode] for m in METRICS}, seed, resamples)


__all__ = ["METRICS", "RATES", "Summary", "episode_metrics", "summarize", "summarize_episodes", "summarize_metrics"]
