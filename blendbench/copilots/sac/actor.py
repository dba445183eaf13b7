"""A trained continuous copilot (SAC, `sac/train.py`): deterministic actions and critic values, computed in numpy.

Evaluation asks the copilot once per step, so its forward passes are numpy on
the checkpoint's weights (float64: a row's values do not depend on its batch),
as the DDQN `Copilot`'s are. Its action is the actor's deterministic one,
tanh(loc), in [-1, 1]^2; its critic value of an (observation, action) pair is
the smaller of its two Q heads' (the clipped double-Q value SAC learns with),
which a continuous arbitrator may compare candidate actions by.

A `ContinuousExpert` is the same networks trained on the `full` view (the 9
values, the pad's x included: `agent=lander_continuous_expert`): IDA's expert on
continuous commands (`experts/ida.py`), whose critic ranks actions per goal.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from blendbench.copilots.common.checkpoints import ASSETS, shipped_checkpoint
from blendbench.copilots.sac.lanes import ACTION_SIZE, OBSERVATION_SIZE, check_task, view_size
from blendbench.copilots.sac.networks import Q_HEADS, deterministic_actions, expected_shapes, mlp, numpy_layers
from blendbench.errors import BlendbenchError
from blendbench.networks.checkpoint import check_widths, load_metadata, load_weights

KIND = "continuous copilot"
WRITER = "blendbench-train agent=<lander|reacher>_continuous_copilot"


SHIPPED_NAMES = {"lunarlander_continuous": "lander_continuous", "lunarreacher_continuous": "reacher_continuous"}  # task -> copilot name


def shipped_continuous_checkpoint(task: str) -> Path:
    """The shipped copilot of continuous `task` (tasks.py): `blendbench/assets/<lander|reacher>_continuous_copilot.pt`."""
    return ASSETS / f"{SHIPPED_NAMES[check_task(task)]}_copilot.pt"


class ContinuousCopilot:
    """A goal-blind SAC copilot: `view` (paper, 7 values) is what it observes, `metadata` how it was trained."""

    view = "paper"
    in_features = OBSERVATION_SIZE
    continuous = True  # it proposes [main, lateral] commands
    kind, writer = KIND, WRITER  # what a checkpoint error calls it, and the command that writes one

    def __init__(self, state_dict, metadata: dict, name: str):
        self.checkpoint: Path | None = None  # the file it was loaded from (`load`)
        self.metadata = metadata
        self.name = name
        self._actor = numpy_layers(state_dict, "actor")
        self._q = [numpy_layers(state_dict, f"q{k}") for k in range(Q_HEADS)]

    @classmethod
    def load(cls, path: str | os.PathLike, name: str | None = None) -> ContinuousCopilot:
        """The copilot at `path` (see `shipped_continuous_checkpoint`); `name` defaults to the metadata's."""
        path, kind = Path(path), cls.kind
        state_dict = load_weights(path, kind, cls.writer)
        metadata = load_metadata(path.with_suffix(".json"), kind, cls.writer)
        if metadata.get("algorithm") != "sac":
            raise BlendbenchError(
                f"{kind} checkpoint {path} was not trained by SAC (its metadata's algorithm is {metadata.get('algorithm')!r}): "
                f"expected one written by {cls.writer}"
            )
        if metadata.get("observation", "paper") != cls.view:
            raise BlendbenchError(
                f"{kind} checkpoint {path} sees the {metadata.get('observation')!r} view: a {kind} sees the {cls.view!r} one ({cls.writer})"
            )
        hidden = metadata.get("hidden")
        check_widths(path.with_suffix(".json"), "hidden", hidden, kind, (cls.in_features + ACTION_SIZE, 2 * ACTION_SIZE))
        expected = expected_shapes(hidden, cls.in_features)
        found = {key: tuple(value.shape) for key, value in state_dict.items()}
        if found != expected:
            widths = "-".join(map(str, hidden))
            raise BlendbenchError(
                f"{kind} checkpoint {path} does not hold the {widths} actor and Q heads of {cls.in_features} inputs: expected shapes {expected}"
            )
        copilot = cls(state_dict, metadata, name or metadata.get("name", path.stem))
        copilot.checkpoint = path
        return copilot

    @classmethod
    def from_config(cls, cfg: Mapping) -> ContinuousCopilot:
        """The copilot a `conf/copilot/*.yaml` group describes (`{name, observation, checkpoint}`, optionally `seed`):
        a null checkpoint is the shipped one, `blendbench/assets/<name>[_seed<k>]_copilot.pt`."""
        if cfg.get("observation", "paper") != cls.view:
            raise BlendbenchError(f"copilot.observation={cfg.get('observation')!r} is not allowed: a continuous copilot sees the '{cls.view}' view")
        return cls.load(cfg.get("checkpoint") or shipped_checkpoint(cfg["name"], cfg.get("seed", 0) or 0), name=cfg["name"])

    def propose_batch(self, obs: np.ndarray) -> tuple[np.ndarray, None]:
        """The deterministic commands (N, 2) of N observations, and no Q-values: what evaluation asks each step."""
        return self.actions_batch(obs), None

    def actions_batch(self, obs: np.ndarray) -> np.ndarray:
        """The deterministic actions, (N, 2) float64 in [-1, 1], for N observations of the paper view, (N, 7)."""
        return deterministic_actions(self._actor, self._checked(obs, 2))

    def act(self, obs: np.ndarray) -> np.ndarray:
        """The deterministic action, (2,), for one observation, (7,)."""
        obs = np.asarray(obs, dtype=np.float64)
        if obs.shape != (self.in_features,):
            raise BlendbenchError(f"copilot '{self.name}' got an observation of shape {obs.shape}: expected ({self.in_features},)")
        return self.actions_batch(obs[None])[0]

    def critic_batch(self, obs: np.ndarray, actions: np.ndarray) -> np.ndarray:
        """min(Q0, Q1), (N,), of N observations (N, 7) and actions (N, 2)."""
        obs = self._checked(obs, 2)
        actions = np.asarray(actions, dtype=np.float64)
        if actions.shape != (len(obs), ACTION_SIZE):
            raise BlendbenchError(f"copilot '{self.name}' got actions of shape {actions.shape}: expected ({len(obs)}, {ACTION_SIZE})")
        x = np.concatenate([obs, actions], axis=1)
        return np.minimum(*(mlp(q, x)[:, 0] for q in self._q))

    def _checked(self, obs: np.ndarray, ndim: int) -> np.ndarray:
        obs = np.asarray(obs, dtype=np.float64)
        if obs.ndim != ndim or obs.shape[1] != self.in_features:
            raise BlendbenchError(f"copilot '{self.name}' got observations of shape {obs.shape}: expected (N, {self.in_features})")
        return obs

    def __repr__(self) -> str:
        return f"{type(self).__name__}(name={self.name!r}, task={self.metadata.get('task')!r})"


EXPERT_TASK = "lunarlander_continuous"  # the one continuous task whose goals are a finite set (IDA's candidate pads)


def shipped_continuous_expert() -> Path:
    """The shipped continuous lander expert, `blendbench/assets/lander_continuous_expert.pt`."""
    return ASSETS / "lander_continuous_expert.pt"


class ContinuousExpert(ContinuousCopilot):
    """A SAC agent of the continuous lander that sees the goal: the `full` view, 9 values (the pad's x last).

    `critic_batch` takes (N, 9) observations: IDA sets their pad's x to each candidate pad."""

    view = "full"
    in_features = view_size(EXPERT_TASK, "full")
    kind, writer = "continuous expert", "blendbench-train agent=lander_continuous_expert"
