"""The DDQN training settings: conf/trainer/ddqn.yaml's keys (conf/train.yaml picks that schema), typed and checked.

The values live in one place, `conf/trainer/ddqn.yaml` (with the source of each);
`TrainSettings.defaults()` reads them from there for use without Hydra.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from importlib.resources import files

from omegaconf import OmegaConf

from blendbench.envs.observations import VIEW_SIZES
from blendbench.errors import BlendbenchError
from blendbench.networks.network import MAX_WEIGHTS, layer_sizes, weight_count
from blendbench.tasks import TASKS

# the composed config's keys that train_from_config reads itself (conf/train.yaml's, and `algorithm`)
NOT_SETTINGS = ("defaults", "algorithm", "copilot", "out", "ship", "name", "observation", "pilot", "resume", "hydra")
LOSSES = ("l2", "smooth_l1")  # torchrl's names: MSE (the paper), Huber (Reddy et al.)
KEEP = ("best", "last", "eval")  # the weights kept: the best 100-episode mean's, the last, or the best greedy evaluation's
REPLAYS = ("uniform", "prioritized")  # replay.py
COLLECT_IN = ("auto", "worker", "trainer")  # pipeline=true: where its batches are flown (collection.py)
DISCRETE_TASKS = tuple(name for name, task in TASKS.items() if not task.continuous)  # DDQN picks one of the 6 actions

# name -> (type, check, what is allowed)
RULES = {
    "seed": (int, lambda v: v >= 0, "an integer >= 0"),
    "flat": (bool, lambda v: True, "true or false"),
    "task": (str, lambda v: v in DISCRETE_TASKS, f"a task with discrete actions, one of {', '.join(DISCRETE_TASKS)} (DDQN picks one of 6 actions)"),
    "max_env_steps": (int, lambda v: v > 0, "a positive integer"),
    "max_episodes": (int, lambda v: v > 0, "a positive integer"),
    "target_mean": (float, lambda v: True, "a finite number, or null for no criterion"),
    "alpha": (float, lambda v: 0 <= v <= 1, "a number in [0, 1], or null"),
    "eps_init": (float, lambda v: 0 <= v <= 1, "a number in [0, 1]"),
    "eps_min": (float, lambda v: 0 <= v <= 1, "a number in [0, 1]"),
    "eps_decay": (float, lambda v: 0 < v <= 1, "a number in (0, 1]"),
    "eps_decay_steps": (int, lambda v: v > 0, "a positive integer, or null"),
    "hidden": (list, lambda v: _hidden_ok(v), f"a list of positive integers, a network of at most {MAX_WEIGHTS:,} weights"),
    "loss": (str, lambda v: v in LOSSES, f"one of {', '.join(LOSSES)}"),
    "grad_clip": (float, lambda v: v > 0, "a positive finite number, or null"),
    "gamma": (float, lambda v: 0 < v <= 1, "a number in (0, 1]"),
    "lr": (float, lambda v: v > 0, "a positive finite number"),
    "batch_size": (int, lambda v: v > 0, "a positive integer"),
    "buffer_size": (int, lambda v: v > 0, "a positive integer"),
    "learning_starts": (int, lambda v: v >= 0, "an integer >= 0"),
    "target_update_interval": (int, lambda v: v > 0, "a positive integer"),
    "num_envs": (int, lambda v: v > 0, "a positive integer"),
    "frames_per_batch": (int, lambda v: v > 0, "a positive integer"),
    "updates_per_batch": (int, lambda v: v >= 0, "an integer >= 0"),
    "keep": (str, lambda v: v in KEEP, f"one of {', '.join(KEEP)}"),
    "eval_interval": (int, lambda v: v > 0, "a positive integer (env steps)"),
    "eval_episodes": (int, lambda v: v > 0, "a positive integer"),
    "eval_seed": (int, lambda v: v >= 0, "an integer >= 0"),
    "preset": (str, lambda v: v != "", "the name of a conf/preset/ file"),
    "n_steps": (int, lambda v: v > 0, "a positive integer"),
    "replay": (str, lambda v: v in REPLAYS, f"one of {', '.join(REPLAYS)}"),
    "priority_alpha": (float, lambda v: 0 <= v <= 1, "a number in [0, 1]"),
    "priority_beta": (float, lambda v: 0 <= v <= 1, "a number in [0, 1]"),
    "compile": (bool, lambda v: True, "true or false"),
    "pipeline": (bool, lambda v: True, "true or false"),
    "collect_in": (str, lambda v: v in COLLECT_IN, f"one of {', '.join(COLLECT_IN)}"),
    "progress": (bool, lambda v: True, "true or false"),
}
ADDED_LATER = {"pipeline": False, "collect_in": "auto"}  # settings newer than some shipped checkpoints: their value where a metadata's settings lack them
NULLABLE = ("target_mean", "alpha", "eps_decay_steps", "grad_clip")  # null: no criterion, no blending, per-episode ε, no clipping


@dataclasses.dataclass
class TrainSettings:
    """Seed, budget, stopping criterion, exploration and DDQN hyperparameters (see conf/trainer/ddqn.yaml)."""

    seed: int
    flat: bool
    task: str  # what it flies (tasks.py): the lander or the reacher
    max_env_steps: int
    max_episodes: int
    target_mean: float | None
    alpha: float | None
    eps_init: float
    eps_min: float
    eps_decay: float
    eps_decay_steps: int | None
    hidden: list[int]
    loss: str
    grad_clip: float | None
    gamma: float
    lr: float
    batch_size: int
    buffer_size: int
    learning_starts: int
    target_update_interval: int
    num_envs: int
    frames_per_batch: int
    updates_per_batch: int
    keep: str
    eval_interval: int
    eval_episodes: int
    eval_seed: int
    preset: str
    n_steps: int
    replay: str
    priority_alpha: float
    priority_beta: float
    compile: bool
    pipeline: bool  # collect the next batch in a second process while this one trains (collection.py)
    collect_in: str  # pipeline=true: where its batches are flown, worker, trainer or auto (collection.py); no number depends on it
    progress: bool

    def __post_init__(self):
        for name, (kind, ok, allowed) in RULES.items():
            if getattr(self, name) is not None or name not in NULLABLE:
                setattr(self, name, checked(name, getattr(self, name), kind, ok, allowed))
        if self.eps_min > self.eps_init:
            raise BlendbenchError(f"eps_min={self.eps_min} is not allowed: it must be <= eps_init={self.eps_init}")
        if self.buffer_size < self.batch_size:
            raise BlendbenchError(f"buffer_size={self.buffer_size} is not allowed: it must be >= batch_size={self.batch_size}")
        if self.frames_per_batch % self.num_envs:
            raise BlendbenchError(
                f"frames_per_batch={self.frames_per_batch} is not allowed: it must be a multiple of num_envs={self.num_envs}"
            )

    @classmethod
    def from_mapping(cls, values: Mapping) -> TrainSettings:
        """Settings from a mapping with exactly the settings' keys (plus NOT_SETTINGS; those ADDED_LATER may be missing)."""
        values = {**ADDED_LATER, **values}
        given = set(values) - set(NOT_SETTINGS)
        unknown, missing = given - set(RULES), set(RULES) - given
        if unknown:
            raise BlendbenchError(f"unknown training settings {sorted(unknown)}: allowed are {', '.join(RULES)}")
        if missing:
            raise BlendbenchError(f"training settings {sorted(missing)} are missing")
        return cls(**{name: values[name] for name in RULES})

    @classmethod
    def defaults(cls, preset: str = "paper") -> TrainSettings:
        """The settings in the packaged conf/train.yaml and conf/trainer/ddqn.yaml (the paper copilot's), with conf/preset/<preset>.yaml's on top."""
        conf = files("blendbench.conf")
        cfg = OmegaConf.merge(OmegaConf.load(conf.joinpath("train.yaml")), OmegaConf.load(conf.joinpath("trainer", "ddqn.yaml")))
        path = files("blendbench.conf").joinpath("preset", f"{preset}.yaml")
        if not path.is_file():
            known = sorted(p.name.removesuffix(".yaml") for p in files("blendbench.conf").joinpath("preset").iterdir() if p.name.endswith(".yaml"))
            raise BlendbenchError(f"unknown preset '{preset}': allowed are {', '.join(known)}")
        cfg = OmegaConf.merge(cfg, OmegaConf.load(path))
        return cls.from_mapping(OmegaConf.to_container(cfg))

    def replace(self, **changes) -> TrainSettings:
        """A copy with `changes` applied (and checked)."""
        return dataclasses.replace(self, **changes)

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)


def _hidden_ok(hidden: list) -> bool:
    """Whether `hidden` is a list of positive widths whose network (on the widest observation) has at most MAX_WEIGHTS weights.

    Checked before anything is allocated: `hidden=[10000000,10000000]` would ask for 10^14 weights.
    """
    widths_ok = len(hidden) > 0 and all(type(n) is int and n > 0 for n in hidden)
    return widths_ok and weight_count(layer_sizes(max(VIEW_SIZES.values()), hidden)) <= MAX_WEIGHTS


def checked(name: str, value, kind: type, ok, allowed: str):
    """`value` as `kind` if it is one and passes `ok` (a float: and is finite), else a one-line error naming it."""
    if kind is float and isinstance(value, int) and not isinstance(value, bool):
        value = float(value)
    if type(value) is not kind or (kind is float and not math.isfinite(value)) or not ok(value):
        raise BlendbenchError(f"{name}={value!r} is not allowed: {name} must be {allowed}")
    return value
