"""Evaluating one condition: an env, a pilot, a copilot and an arbitrator over seeded episodes."""

from __future__ import annotations

import time
from pathlib import Path
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from blendbench.envs.landers import checked_env
from blendbench.envs.shared_control import SharedLunarLander
from blendbench.errors import BlendbenchError
from blendbench.evaluation.batched import run_episodes_batched
from blendbench.evaluation.episode import Episode, QCopilot, run_episode
from blendbench.evaluation.identity import ConditionIdentity, condition_identity
from blendbench.evaluation.metrics import METRICS, Summary, episode_metrics, summarize_metrics
from blendbench.pilots import make_pilot
from blendbench.pilots.factory import checked_pilot
from blendbench.provenance import file_sha256
from blendbench.seeding import episode_seeds


@dataclass
class ConditionResult:
    """A condition's identity, its summaries, and the episodes they came from."""

    env: str
    pilot: str
    copilot: str
    arbitrator: str
    params: dict[str, float]
    seed: int
    episodes: int
    last_n: int | None
    summaries: dict[str, Summary]
    wall_s: float
    episode_log: list[Episode] = field(repr=False, default_factory=list)
    identity: ConditionIdentity | None = None  # None: made from the fields above (a result built by hand)
    bootstrap: int = 10_000  # the resamples of its bootstrap intervals

    def __post_init__(self) -> None:
        if self.identity is None:
            arbitrator = {"name": self.arbitrator, **self.params}
            self.identity = condition_identity({"name": self.env}, {"name": self.pilot}, self.copilot, None, "", None, arbitrator,
                                               self.seed, self.episodes, self.last_n, self.bootstrap)


def copilot_provenance(copilot) -> tuple[int | None, str, str | None]:
    """The copilot's training seed (its metadata's), checkpoint content hash, and its path unless it is a shipped one."""
    from blendbench.copilots.common.checkpoints import ASSETS

    path = getattr(copilot, "checkpoint", None)
    seed = getattr(copilot, "metadata", {}).get("seed")
    if path is None:
        return seed, "", None
    return seed, file_sha256(path), None if Path(path).resolve().parent == ASSETS else str(path)


def check_episode_counts(episodes: int, last_n: int | None) -> None:
    if not isinstance(episodes, int) or episodes < 1:
        raise BlendbenchError(f"episodes={episodes!r} is not allowed: it must be a whole number >= 1")
    if last_n is not None and (not isinstance(last_n, int) or not 1 <= last_n <= episodes):
        raise BlendbenchError(f"last_n={last_n!r} is not allowed: it must be null or a whole number in 1..episodes ({episodes})")


def _one_at_a_time(env: SharedLunarLander, pilot, copilot: QCopilot, seeds: list[int], on_episode) -> list[Episode]:
    if pilot.needs_window:
        pilot.attach(env)  # its caption names the condition
    log = []
    try:
        for episode_seed in seeds:
            log.append(run_episode(env, pilot, copilot, episode_seed))
            if pilot.needs_window:
                pilot.episode_over(log[-1].outcome, log[-1].on_pad)  # the person sees how it ended
            if on_episode is not None:
                on_episode(log[-1])
    finally:
        if pilot.needs_window:
            pilot.close()
    return log


def evaluate_condition(
    env_config: Mapping[str, Any],
    pilot_config: Mapping[str, Any],
    copilot: QCopilot,
    arbitrator_config: Mapping[str, Any],
    seed: int = 0,
    episodes: int = 100,
    last_n: int | None = None,
    resamples: int = 10_000,
    on_episode: Callable[[Episode], None] | None = None,
    lanes: int = 16,
) -> ConditionResult:
    """Fly `episodes` seeded episodes and summarise them (only the last `last_n`, if given).

    `lanes` > 1 flies that many episodes in lockstep (`run_episodes_batched`, the
    same episodes, faster); `lanes=1` flies them one at a time through the
    PettingZoo API, as it always does for a pilot that needs a window (a person
    at the keyboard). `on_episode` is called after every episode (a progress bar, a recorder).
    The env and pilot configs are checked and normalised first (`checked_env`, `checked_pilot`): the
    values flown are the ones the identity names.
    """
    check_episode_counts(episodes, last_n)
    if not isinstance(lanes, int) or lanes < 1:
        raise BlendbenchError(f"lanes={lanes!r} is not allowed: it must be a whole number >= 1")
    env_config = checked_env(env_config)
    pilot_config = checked_pilot(pilot_config, env_config.get("name", "lunarlander"))
    pilot = make_pilot(pilot_config, env_config.get("name", "lunarlander"))

    def make_env() -> SharedLunarLander:
        return SharedLunarLander.from_config(env_config, arbitrator_config, copilot.view, "rgb_array" if pilot.needs_window else None)

    seeds = episode_seeds(seed, episodes)
    env = make_env()
    start = time.perf_counter()
    if lanes > 1 and not pilot.needs_window:
        log = run_episodes_batched(make_env, lambda: make_pilot(pilot_config, pilot.task), copilot, seeds, lanes, on_episode)
    else:
        log = _one_at_a_time(env, pilot, copilot, seeds, on_episode)
    arbitrator = env.arbitrator
    scored = [episode_metrics(ep) for ep in (log[-last_n:] if last_n else log)]
    copilot_seed, copilot_sha, checkpoint = copilot_provenance(copilot)
    name = getattr(copilot, "name", "copilot")
    identity = condition_identity(env_config, pilot_config, name, copilot_seed, copilot_sha, checkpoint, arbitrator_config,
                                  seed, episodes, last_n, resamples)
    return ConditionResult(
        env=env_config.get("name", "lunarlander"),
        pilot=pilot_config["name"],
        copilot=name,
        arbitrator=arbitrator.name,
        params=arbitrator.params(),
        seed=seed,
        episodes=episodes,
        last_n=last_n,
        summaries=summarize_metrics({m: [e[m] for e in scored] for m in METRICS}, seed, resamples),
        wall_s=time.perf_counter() - start,
        episode_log=log,
        identity=identity,
        bootstrap=resamples,
    )
