"""One condition (an env, a pilot, a copilot and an arbitrator over seeded episodes), and evaluating it.

A `Condition` is built and checked once, from the composed Hydra config
(`Condition.from_config`) or from its parts: every setting is checked and
normalised as it is built (one line naming a bad value, before anything is
flown), so the values flown are the ones its identity (`identity.identify`) names.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from blendbench.envs.shared_control import SharedLunarLander
from blendbench.errors import BlendbenchError
from blendbench.evaluation.batched import run_episodes_batched
from blendbench.evaluation.episode import Episode, QCopilot, run_episode
from blendbench.evaluation.identity import ConditionIdentity, CopilotProvenance, identify
from blendbench.evaluation.metrics import METRICS, Summary, episode_metrics, summarize_metrics
from blendbench.settings import seed_number, shown, whole_number


@dataclass(frozen=True)
class Condition:
    """Every setting of one condition but the copilot's weights, checked and normalised when it is built.

    `arbitrator` is `{name, **params}` (a `_target_` one keeps its `_target_`), named as
    `checked_arbitrator` names it; `copilot` is the copilot's config (conf/copilot/), which
    `load_copilot` reads. `last_n`: summarise only the last `last_n` episodes.
    """

    env: Mapping[str, Any]
    pilot: Mapping[str, Any]
    arbitrator: Mapping[str, Any]
    copilot: Mapping[str, Any] = field(default_factory=dict)
    seed: int = 0
    episodes: int = 100
    last_n: int | None = None
    bootstrap: int = 10_000

    def __post_init__(self) -> None:
        from blendbench.arbitrators.base import check_supports
        from blendbench.arbitrators.registry import checked_arbitrator
        from blendbench.envs.landers import checked_env
        from blendbench.pilots.factory import checked_pilot
        from blendbench.tasks import get_task

        seed_number("seed", self.seed)
        whole_number("episodes", self.episodes, 1)
        if self.last_n is not None and not 1 <= whole_number("last_n", self.last_n, 1) <= self.episodes:
            raise BlendbenchError(f"last_n={self.last_n} is not allowed: it must be null or a whole number in 1..episodes ({self.episodes})")
        whole_number("bootstrap", self.bootstrap, 1)
        env = checked_env({"name": "lunarlander", **self.env})
        _check_numbers(self.arbitrator)
        cls, name, params = checked_arbitrator(self.arbitrator)
        check_supports(cls, get_task(env["name"]))
        target = {"_target_": self.arbitrator["_target_"]} if "_target_" in self.arbitrator else {}
        object.__setattr__(self, "env", env)
        object.__setattr__(self, "pilot", checked_pilot(self.pilot, env["name"]))
        object.__setattr__(self, "arbitrator", {"name": name, **target, **params})
        object.__setattr__(self, "copilot", dict(self.copilot))

    @classmethod
    def from_config(cls, cfg: Mapping[str, Any], arbitrator: Mapping[str, Any]) -> Condition:
        """The condition of the composed config `cfg` (conf/config.yaml) with one of its arbitrator configs."""
        return cls(_plain(cfg["env"]), _plain(cfg["pilot"]), _plain(arbitrator), _plain(cfg["copilot"]), cfg["seed"], cfg["episodes"],
                   cfg["last_n"], cfg["bootstrap"])

    @property
    def task(self) -> str:
        return self.env["name"]


def conditions_of(cfg: Mapping[str, Any]) -> list[Condition]:
    """The run's conditions: the `+arbitrator=` one, else one per arbitrator of the comparison."""
    if "arbitrator" not in cfg and "comparison" not in cfg:
        name = cfg["env"]["name"]
        raise BlendbenchError(f"env={name} has no default comparison (conf/comparison/{name}.yaml): name one with +arbitrator=...")
    arbitrators = [cfg["arbitrator"]] if "arbitrator" in cfg else list(cfg["comparison"]["conditions"])
    return [Condition.from_config(cfg, arbitrator) for arbitrator in arbitrators]


def _plain(config: Any) -> Any:
    """A composed (OmegaConf) config as plain dicts and lists, its interpolations resolved; a plain one as it is."""
    from omegaconf import OmegaConf

    return OmegaConf.to_container(config, resolve=True) if OmegaConf.is_config(config) else config


def _check_numbers(arbitrator: Mapping[str, Any]) -> None:
    """β and α given to an arbitrator are numbers: `true` is not taken for 1."""
    for key in ("beta", "alpha"):
        if key in arbitrator and isinstance(arbitrator[key], (bool, str)):
            raise BlendbenchError(f"arbitrator.{key}={shown(arbitrator[key])} is not allowed: {key} must be a number in [0, 1]")


@dataclass
class ConditionResult:
    """A condition, its identity, its summaries, and the episodes (with their metrics) they came from."""

    condition: Condition
    identity: ConditionIdentity
    provenance: CopilotProvenance  # which copilot flew it
    arbitrator: str  # the arbitrator's name
    params: dict[str, float]  # the arbitrator's own parameters (`Arbitrator.params`)
    summaries: dict[str, Summary]
    wall_s: float
    episode_log: list[Episode] = field(repr=False, default_factory=list)
    metrics: list[dict[str, float]] = field(repr=False, default_factory=list)  # `episode_metrics` of each episode, in order

    @property
    def copilot(self) -> str:
        return self.provenance.name

    @property
    def env(self) -> str:
        return self.condition.task

    @property
    def pilot(self) -> str:
        return self.condition.pilot["name"]

    @property
    def seed(self) -> int:
        return self.condition.seed

    @property
    def episodes(self) -> int:
        return self.condition.episodes

    @property
    def last_n(self) -> int | None:
        return self.condition.last_n

    @property
    def bootstrap(self) -> int:
        return self.condition.bootstrap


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


def evaluate(
    condition: Condition,
    copilot: QCopilot,
    on_episode: Callable[[Episode], None] | None = None,
    lanes: int = 16,
) -> ConditionResult:
    """Fly the condition's seeded episodes and summarise them (only the last `last_n`, if it has one).

    `lanes` > 1 flies that many episodes in lockstep (`run_episodes_batched`, the
    same episodes, faster), each lane with its own arbitrator and pilot (each holds
    per-episode state); `lanes=1` flies them one at a time through the PettingZoo
    API, with one of each, as it always does for a pilot that needs a window (a person
    at the keyboard). `on_episode` is called after every episode (a progress bar, a recorder).
    """
    from blendbench.pilots import make_pilot, pilot_registry
    from blendbench.seeding import episode_seeds

    whole_number("lanes", lanes, 1)
    windowed = pilot_registry.get(condition.pilot["name"]).needs_window

    def make_env() -> SharedLunarLander:
        return SharedLunarLander.from_config(condition.env, condition.arbitrator, copilot.view, "rgb_array" if windowed else None)

    seeds = episode_seeds(condition.seed, condition.episodes)
    start = time.perf_counter()
    if lanes > 1 and not windowed:
        log = run_episodes_batched(make_env, lambda: make_pilot(condition.pilot, condition.task), copilot, seeds, lanes, on_episode)
    else:
        log = _one_at_a_time(make_env(), make_pilot(condition.pilot, condition.task), copilot, seeds, on_episode)
    metrics = [episode_metrics(ep) for ep in log]
    scored = metrics[-condition.last_n:] if condition.last_n else metrics
    provenance = CopilotProvenance.of(copilot)
    return ConditionResult(
        condition=condition,
        identity=identify(condition, provenance),
        provenance=provenance,
        arbitrator=condition.arbitrator["name"],
        params=log[0].params,  # an arbitrator's parameters are its config's: the same in every episode
        summaries=summarize_metrics({m: [e[m] for e in scored] for m in METRICS}, condition.seed, condition.bootstrap),
        wall_s=time.perf_counter() - start,
        episode_log=log,
        metrics=metrics,
    )
