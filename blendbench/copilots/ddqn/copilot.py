"""The trained DDQN copilot: Q-values and greedy actions, computed in numpy.

Evaluation asks the copilot once per step, so its forward pass is numpy on the
checkpoint's weights: about 10 µs at batch 1, against about 60 µs for the same
network in torch (reference/perf-baselines.md, section 2).
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from blendbench.copilots.common.checkpoints import ASSETS, shipped_checkpoint
from blendbench.networks.checkpoint import StateDict, load_checkpoint
from blendbench.networks.network import forward, numpy_layers
from blendbench.envs.observations import VIEW_SIZES
from blendbench.errors import BlendbenchError

SHIPPED = ASSETS / "paper_copilot.pt"
CONFIG_KEYS = ("name", "observation", "checkpoint")
OPTIONAL_KEYS = ("seed",)  # the training seed of a shipped copilot (0: the one shipped first)


class Copilot:
    """A DDQN copilot: `view` names what it observes, `metadata` how it was trained."""

    continuous = False  # it proposes the 6 discrete actions

    def __init__(self, state_dict: StateDict, view: str, metadata: dict, name: str):
        self.checkpoint: Path | None = None  # the file it was loaded from (`load`)
        self.view = view
        self.metadata = metadata
        self.name = name
        self.in_features = VIEW_SIZES[view]
        self._layers = numpy_layers(state_dict, np.float64)  # float64: a row's Q-values do not depend on its batch

    @classmethod
    def load(cls, path: str | os.PathLike | None = None, view: str = "paper", name: str | None = None) -> Copilot:
        """The copilot at `path` (None: the shipped paper copilot); `name` defaults to the metadata's."""
        path = SHIPPED if path is None else Path(path)
        state_dict, metadata = load_checkpoint(path, view)
        copilot = cls(state_dict, view, metadata, name or metadata.get("name", path.stem))
        copilot.checkpoint = path  # its content hash is part of every condition's identity (evaluation/identity.py)
        return copilot

    @classmethod
    def from_config(cls, cfg: Mapping) -> Copilot:
        """The copilot a `conf/copilot/*.yaml` group describes: `{name, observation, checkpoint}` and an optional `seed`.

        A null checkpoint is the shipped one of that name and training seed,
        `blendbench/assets/<name>[_seed<k>]_copilot.pt` (seed 0, the default: `<name>_copilot.pt`).
        """
        unknown = set(cfg) - set(CONFIG_KEYS) - set(OPTIONAL_KEYS)
        missing = set(CONFIG_KEYS) - set(cfg)
        if unknown or missing:
            raise BlendbenchError(
                f"copilot config keys {sorted(unknown or missing)} are {'not allowed' if unknown else 'missing'}: "
                f"a copilot config has exactly {', '.join(CONFIG_KEYS)} (and optionally {', '.join(OPTIONAL_KEYS)})"
            )
        seed = cfg.get("seed", 0)
        if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
            raise BlendbenchError(f"copilot.seed={seed!r} is not allowed: it must be a whole number >= 0 (a shipped training seed)")
        path = cfg["checkpoint"] or shipped_checkpoint(cfg["name"], seed)
        if not cfg["checkpoint"] and seed and not Path(path).is_file():
            shipped = sorted(p.name for p in ASSETS.glob(f"{cfg['name']}*_copilot.pt"))
            raise BlendbenchError(f"copilot.seed={seed}: no shipped checkpoint {Path(path).name}; shipped are {', '.join(shipped)}")
        return cls.load(path, view=cfg["observation"], name=cfg["name"])

    def q_values(self, obs: np.ndarray) -> np.ndarray:
        """The 6 Q-values for one observation of the copilot's view."""
        obs = np.asarray(obs, dtype=np.float64)
        if obs.shape != (self.in_features,):
            raise BlendbenchError(f"copilot '{self.name}' got an observation of shape {obs.shape}: expected ({self.in_features},)")
        return self._forward(obs)

    def q_values_batch(self, obs: np.ndarray) -> np.ndarray:
        """The Q-values, shape (N, 6), for N observations, shape (N, d)."""
        obs = np.asarray(obs, dtype=np.float64)
        if obs.ndim != 2 or obs.shape[1] != self.in_features:
            raise BlendbenchError(f"copilot '{self.name}' got observations of shape {obs.shape}: expected (N, {self.in_features})")
        return self._forward(obs)

    def propose_batch(self, obs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The greedy actions (N,) and the Q-values (N, 6) of N observations: what evaluation asks each step."""
        q = self.q_values_batch(obs)
        return q.argmax(axis=1), q

    def act(self, obs: np.ndarray) -> int:
        """The greedy action: the argmax of the Q-values."""
        return int(np.argmax(self.q_values(obs)))

    def _forward(self, x: np.ndarray) -> np.ndarray:
        return forward(self._layers, x)

    def __repr__(self) -> str:
        return f"Copilot(name={self.name!r}, view={self.view!r})"
