"""The trained copilot: Q-values and greedy actions, computed in numpy.

Evaluation asks the copilot once per step, so its forward pass is numpy on the
checkpoint's weights: about 10 µs at batch 1, against about 60 µs for the same
network in torch (reference/perf-baselines.md, section 2).
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from blendbench.copilots.checkpoint import StateDict, load_checkpoint
from blendbench.envs.observations import VIEW_SIZES
from blendbench.errors import BlendbenchError

SHIPPED = Path(__file__).resolve().parent.parent / "assets" / "paper_copilot.pt"
CONFIG_KEYS = ("name", "observation", "checkpoint")


class Copilot:
    """A DDQN copilot: `view` names what it observes, `metadata` how it was trained."""

    def __init__(self, state_dict: StateDict, view: str, metadata: dict, name: str):
        self.view = view
        self.metadata = metadata
        self.name = name
        self.in_features = VIEW_SIZES[view]
        # (W transposed, b) per layer, so that x @ W + b is the torch Linear; in float64, so that a
        # row's Q-values do not depend on the batch it came in (float32 BLAS results do, in the last bits)
        self._layers = [
            (state_dict[f"{i}.weight"].numpy().T.astype(np.float64), state_dict[f"{i}.bias"].numpy().astype(np.float64))
            for i in sorted({int(key.split(".")[0]) for key in state_dict})
        ]

    @classmethod
    def load(cls, path: str | os.PathLike | None = None, view: str = "paper", name: str | None = None) -> Copilot:
        """The copilot at `path` (None: the shipped paper copilot); `name` defaults to the metadata's."""
        path = SHIPPED if path is None else Path(path)
        state_dict, metadata = load_checkpoint(path, view)
        return cls(state_dict, view, metadata, name or metadata.get("name", path.stem))

    @classmethod
    def from_config(cls, cfg: Mapping) -> Copilot:
        """The copilot a `conf/copilot/*.yaml` group describes: `{name, observation, checkpoint}`."""
        unknown = set(cfg) - set(CONFIG_KEYS)
        missing = set(CONFIG_KEYS) - set(cfg)
        if unknown or missing:
            raise BlendbenchError(
                f"copilot config keys {sorted(unknown or missing)} are {'not allowed' if unknown else 'missing'}: "
                f"a copilot config has exactly {', '.join(CONFIG_KEYS)}"
            )
        return cls.load(cfg["checkpoint"], view=cfg["observation"], name=cfg["name"])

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

    def act(self, obs: np.ndarray) -> int:
        """The greedy action: the argmax of the Q-values."""
        return int(np.argmax(self.q_values(obs)))

    def _forward(self, x: np.ndarray) -> np.ndarray:
        for weight, bias in self._layers[:-1]:
            x = np.maximum(x @ weight + bias, 0.0)
        weight, bias = self._layers[-1]
        return x @ weight + bias

    def __repr__(self) -> str:
        return f"Copilot(name={self.name!r}, view={self.view!r})"
