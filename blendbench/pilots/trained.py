"""The `trained` pilot: a DDQN that sees the pad, flying greedily on its Q-values.

Trained by `blendbench-train agent=trained_pilot` (the real env, all 9 values,
docs/reddy.md); the shipped one is `blendbench/assets/trained_pilot.pt`. Like
Reddy et al.'s optimal pilot it can be the base that the `noisy` and `laggy`
pilots corrupt (`pilot.base=trained`). Its Q-values are computed in numpy
(float64, so a row's action does not depend on its batch), and `act_batch`
is one batched forward pass for all lanes.
"""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np

from blendbench.pilots.base import Pilot, register_pilot
from blendbench.settings import PATH

SHIPPED = Path(__file__).resolve().parent.parent / "assets" / "trained_pilot.pt"
OBSERVATION_SIZE = 9


@functools.cache
def load_trained(path: Path):
    """The checkpoint's layers (float64) and metadata, read once per process (without torch: networks/pt_reader.py)."""
    from blendbench.networks.checkpoint import load_network
    from blendbench.networks.network import numpy_layers

    state_dict, metadata = load_network(path, OBSERVATION_SIZE, "the pilot's 9-value observation", kind="pilot")
    return numpy_layers(state_dict, np.float64), metadata


def _q_values(layers, observations: np.ndarray) -> np.ndarray:
    from blendbench.networks.network import forward

    return forward(layers, np.asarray(observations, dtype=np.float64))


@register_pilot("trained")
class TrainedPilot(Pilot):
    """The greedy action of the DDQN at `checkpoint` (None: the shipped one). It is deterministic."""

    settings = {"checkpoint": PATH}

    def __init__(self, checkpoint: str | None = None):
        super().__init__()
        self.path = Path(checkpoint).resolve() if checkpoint else SHIPPED
        self._layers, self.metadata = load_trained(self.path)

    @classmethod
    def act_batch(cls, pilots, observations):
        """One forward pass for all rows when the pilots share a checkpoint (they do in a condition)."""
        if any(p._layers is not pilots[0]._layers for p in pilots):
            return np.array([_q_values(p._layers, o[None]).argmax(axis=1)[0] for p, o in zip(pilots, observations)], dtype=np.int64)
        return _q_values(pilots[0]._layers, observations).argmax(axis=1)
