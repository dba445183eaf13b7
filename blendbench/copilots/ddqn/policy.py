"""The acting policy of training and of its greedy evaluations: proposals for all lanes from numpy views of the weights."""

from __future__ import annotations

import numpy as np
import torch
from tensordict import TensorDict

from blendbench.actions import N_ACTIONS
from blendbench.networks.network import Layers, forward


class LanePolicy:
    """The agent's proposals for all lanes, from the Q-values of the weights `acting` (numpy views, `networks/network.py`).

    Greedy when α > 0 (the env's Q-value blending with the pilot explores), else
    ε-greedy; `epsilon` is set before each batch. It also hands the env its
    Q-values, which the env's arbitrator reads. A policy as torchrl's Collector
    calls it: it reads `in_keys` from a TensorDict and writes `out_keys` into it.
    """

    in_keys = ["observation"]
    out_keys = ["action", "q_values"]

    def __init__(self, acting: Layers, alpha: float | None, rng: np.random.Generator):
        self.acting, self.alpha, self.rng = acting, alpha, rng
        self.epsilon = 1.0

    def __call__(self, tensordict: TensorDict) -> TensorDict:
        q = forward(self.acting, tensordict["observation"].numpy())
        tensordict["action"] = torch.from_numpy(_choose(q, self.epsilon, self.alpha, self.rng))
        tensordict["q_values"] = torch.from_numpy(q)
        return tensordict


def _choose(q: np.ndarray, eps: float, alpha: float | None, rng: np.random.Generator) -> np.ndarray:
    """The agent's proposals: greedy when α > 0 (no ε: the env blends with the pilot), else ε-greedy on the Q-values."""
    if alpha:
        return q.argmax(axis=1)
    explore = rng.random(len(q)) < eps
    return np.where(explore, rng.integers(0, N_ACTIONS, len(q)), q.argmax(axis=1))
