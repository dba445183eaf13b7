"""The `cloned` pilot: a behaviour-cloned copy of a recorded person, flying closed loop.

A small MLP classifier (15 -> 64 -> 64 -> 6, ReLU) trained on recorded pilot
observations -> pilot actions by `blendbench-study clone` (`blendbench.study.cloning`).
Its input is the 9-value observation and a one-hot of the pilot's previous
action (no input at the start of an episode): a person holds a key for many
frames, and a classifier of the state alone cannot tell "still holding" from
"just pressed". It samples its action from the predicted probabilities with the
pilot's seeded RNG.

Measured on a recording of the simulated `laggy` pilot (300 episodes, 73,708
steps; then 100 closed-loop episodes under BL on the recording's seeds): this
clone predicts 88% of held-out actions and changes action 296 times a minute
(the recording: 302); the same network on the state alone predicts 53% and
changes action 1,437 times a minute. Taking the most probable action instead of
sampling locks onto one key (70 changes a minute, every episode crashed), so
the pilot always samples.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from blendbench.actions import N_ACTIONS, NO_INPUT
from blendbench.errors import BlendbenchError
from blendbench.pilots.base import Pilot, register_pilot
from blendbench.settings import PATH

KIND = "blendbench-clone"
OBSERVATION_SIZE = 9
IN_FEATURES = OBSERVATION_SIZE + N_ACTIONS
HIDDEN = (64, 64)
WRITER = "blendbench-study clone"


def clone_features(observations: np.ndarray, previous_actions: np.ndarray) -> np.ndarray:
    """The network's inputs, shape (N, 15): observations (N, 9) and a one-hot of the previous actions (N,)."""
    onehot = np.eye(N_ACTIONS, dtype=np.float32)[np.asarray(previous_actions, dtype=np.int64)]
    return np.hstack([np.asarray(observations, dtype=np.float32).reshape(-1, OBSERVATION_SIZE), onehot])


def make_clone_network():
    """The torch classifier (logits of the 6 actions): blendbench's ReLU network, 15 -> 64 -> 64 -> 6."""
    from blendbench.networks.network import make_network

    return make_network(IN_FEATURES, HIDDEN)


@register_pilot("cloned")
class ClonedPilot(Pilot):
    """Acts as the person a `blendbench-study clone` model was trained on; `model` is its .pt file."""

    settings = {"model": PATH}

    def __init__(self, model: str | None = None):
        super().__init__()
        if model is None:
            raise BlendbenchError("pilot=cloned needs pilot.model=PATH: a .pt file written by blendbench-study clone")
        self.path = Path(model)
        self.layers, self.metadata = _load(self.path)
        self.previous = NO_INPUT

    def reset(self, seed=None):
        super().reset(seed)
        self.previous = NO_INPUT

    def probabilities(self, observation: np.ndarray) -> np.ndarray:
        """The clone's probability of each action, given the observation and its previous action."""
        from blendbench.networks.network import forward

        logits = forward(self.layers, clone_features(observation, [self.previous])[0]).astype(np.float64)
        p = np.exp(logits - logits.max())
        return p / p.sum()

    def act(self, observation):
        self.previous = int(self.rng.choice(N_ACTIONS, p=self.probabilities(observation)))
        return self.previous


def _load(path: Path):
    """The clone's layers (numpy, float32) and metadata, checked (read without torch: networks/pt_reader.py)."""
    from blendbench.networks.checkpoint import load_network
    from blendbench.networks.network import numpy_layers

    state_dict, metadata = load_network(path, IN_FEATURES, "the clone's observation and previous action", "cloned pilot", WRITER, HIDDEN)
    if metadata.get("kind") != KIND:
        raise BlendbenchError(f"cloned pilot model {path}: its .json is not a clone's metadata; expected the .pt and .json written by {WRITER}")
    return [(w.copy(), b.copy()) for w, b in numpy_layers(state_dict)], metadata
