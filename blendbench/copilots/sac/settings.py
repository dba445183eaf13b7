"""The SAC training settings (`algorithm: sac`): the keys of conf/agent/<lander|reacher>_continuous_copilot.yaml, typed and checked.

A SAC agent's YAML sets every one of them (on top of conf/train.yaml, whose
DDQN values it shares the names of where the meaning is the same: seed, lr,
gamma, batch_size, ...). train.yaml's DDQN-only keys (ε, the target copy,
n-step and prioritized replay, the preset, ...) mean nothing to SAC: a run that
changes one of them is refused on one line, rather than run without it.
`observation` (the agent's view, shared with the DDQN configs) is `paper` for a
goal-blind copilot and `full` for an expert that sees the goal (IDA's).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from importlib.resources import files

from omegaconf import OmegaConf

from blendbench.copilots.sac.lanes import TASKS, VIEWS
from blendbench.copilots.ddqn.settings import NOT_SETTINGS, RULES as DDQN_RULES, checked
from blendbench.errors import BlendbenchError

KEEP = ("eval", "best", "last")  # the weights kept: the best greedy evaluation's, the best 100-episode mean's, or the last
# train.yaml's keys that only DDQN reads: a SAC run must leave them as train.yaml has them
DDQN_ONLY = (
    "max_episodes", "alpha", "eps_init", "eps_min", "eps_decay", "eps_decay_steps", "loss", "grad_clip", "target_update_interval",
    "n_steps", "replay", "priority_alpha", "priority_beta", "compile", "pipeline", "preset", "pilot", "resume",
)

# name -> (type, check, what is allowed); the settings both trainers read are checked as DDQN checks them
_RULES = {
    "task": (str, lambda v: v in TASKS, f"a task with continuous actions, one of {', '.join(TASKS)} (SAC's actions are continuous)"),
    "seed": DDQN_RULES["seed"],
    "flat": DDQN_RULES["flat"],
    "max_env_steps": DDQN_RULES["max_env_steps"],
    "target_mean": DDQN_RULES["target_mean"],
    "hidden": DDQN_RULES["hidden"],
    "gamma": DDQN_RULES["gamma"],
    "tau": (float, lambda v: 0 < v <= 1, "a number in (0, 1]"),
    "lr": DDQN_RULES["lr"],
    "alpha_init": (float, lambda v: v > 0, "a positive finite number"),
    "batch_size": DDQN_RULES["batch_size"],
    "buffer_size": DDQN_RULES["buffer_size"],
    "learning_starts": DDQN_RULES["learning_starts"],
    "num_envs": DDQN_RULES["num_envs"],
    "frames_per_batch": DDQN_RULES["frames_per_batch"],
    "updates_per_batch": DDQN_RULES["updates_per_batch"],
    "keep": (str, lambda v: v in KEEP, f"one of {', '.join(KEEP)}"),
    "eval_interval": DDQN_RULES["eval_interval"],
    "eval_episodes": DDQN_RULES["eval_episodes"],
    "eval_seed": DDQN_RULES["eval_seed"],
    "progress": DDQN_RULES["progress"],
}
NULLABLE = ("target_mean",)


@dataclasses.dataclass
class SACSettings:
    """Task, seed, budget, stopping criterion and SAC hyperparameters (see conf/agent/lander_continuous_copilot.yaml)."""

    task: str
    seed: int
    flat: bool
    max_env_steps: int
    target_mean: float | None
    hidden: list[int]
    gamma: float
    tau: float
    lr: float
    alpha_init: float
    batch_size: int
    buffer_size: int
    learning_starts: int
    num_envs: int
    frames_per_batch: int
    updates_per_batch: int
    keep: str
    eval_interval: int
    eval_episodes: int
    eval_seed: int
    progress: bool
    observation: str = "paper"  # the view: paper (goal-blind, 7 values) or full (the goal included)

    def __post_init__(self):
        if self.observation not in VIEWS:
            raise BlendbenchError(f"observation={self.observation!r} is not allowed with algorithm=sac: one of {', '.join(VIEWS)}")
        for name, (kind, ok, allowed) in _RULES.items():
            if getattr(self, name) is not None or name not in NULLABLE:
                setattr(self, name, checked(name, getattr(self, name), kind, ok, allowed))
        if self.buffer_size < self.batch_size:
            raise BlendbenchError(f"buffer_size={self.buffer_size} is not allowed: it must be >= batch_size={self.batch_size}")
        if self.frames_per_batch % self.num_envs:
            raise BlendbenchError(
                f"frames_per_batch={self.frames_per_batch} is not allowed: it must be a multiple of num_envs={self.num_envs}"
            )
        if self.flat and self.task != "lunarlander_continuous":
            raise BlendbenchError(f"flat=true is not allowed with task={self.task}: the flat training variant is the lander's")

    @classmethod
    def from_mapping(cls, values: Mapping) -> SACSettings:
        """Settings from a composed train config: the SAC keys, and train.yaml's DDQN-only keys at train.yaml's values."""
        ddqn_defaults = _ddqn_defaults()
        for key in DDQN_ONLY:
            if key in values and values[key] != ddqn_defaults.get(key):
                raise BlendbenchError(
                    f"{key}={_shown(values[key])} is not allowed with algorithm=sac: {key} is a DDQN setting (SAC's are {', '.join(_RULES)})"
                )
        given = set(values) - set(NOT_SETTINGS) - set(DDQN_ONLY) - {"algorithm"}
        unknown, missing = given - set(_RULES), set(_RULES) - given
        if unknown:
            raise BlendbenchError(f"unknown SAC training settings {sorted(unknown)}: allowed are {', '.join(_RULES)}")
        if missing:
            raise BlendbenchError(f"SAC training settings {sorted(missing)} are missing")
        return cls(**{name: values[name] for name in _RULES}, observation=values.get("observation", "paper"))

    @classmethod
    def defaults(cls, agent: str = "lander_continuous_copilot") -> SACSettings:
        """The settings of the packaged conf/agent/<agent>.yaml, on top of conf/train.yaml's."""
        conf = files("blendbench.conf")
        cfg = OmegaConf.merge(OmegaConf.load(conf.joinpath("train.yaml")), OmegaConf.load(conf.joinpath("agent", f"{agent}.yaml")))
        values = OmegaConf.to_container(cfg)
        return cls.from_mapping({k: v for k, v in values.items() if k in _RULES or k == "observation"})

    def replace(self, **changes) -> SACSettings:
        """A copy with `changes` applied (and checked)."""
        return dataclasses.replace(self, **changes)

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)


def _ddqn_defaults() -> dict:
    """conf/train.yaml's own values (its DDQN-only keys are plain values, never interpolations)."""
    cfg = OmegaConf.load(files("blendbench.conf").joinpath("train.yaml"))
    return {key: OmegaConf.to_container(cfg)[key] for key in DDQN_ONLY if key in cfg}


def _shown(value) -> str:
    if isinstance(value, bool):
        return str(value).lower()
    return "null" if value is None else str(value)
