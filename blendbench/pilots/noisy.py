"""The `noisy` pilot of Reddy et al.: an optimal pilot whose actions are corrupted at random."""

import numpy as np

from blendbench.arbitrators.base import check_unit_interval
from blendbench.pilots.base import Pilot, register_pilot


@register_pilot("noisy")
class NoisyPilot(Pilot):
    """Two independent corruptions of the base pilot's action, as in Reddy's public notebook.

    With probability `noise_prob` the main engine is flipped ((a + 3) mod 6); with
    probability `noise_prob`, independently, the steering switches to one of the
    other two options, uniformly. Default 0.15 each (any corruption: 1 - 0.85^2 ≈ 0.28).
    """

    def __init__(self, base: Pilot, noise_prob: float = 0.15):
        super().__init__()
        self.base = base
        self.noise_prob = check_unit_interval("noise_prob", noise_prob)

    def reset(self, seed=None):
        super().reset(seed)
        self.base.start_episode(self.rng.integers(2**63))

    @classmethod
    def act_batch(cls, pilots, observations):
        actions = type(pilots[0].base).act_batch([p.base for p in pilots], observations)
        return np.array([p._corrupt(int(a)) for p, a in zip(pilots, actions)], dtype=np.int64)

    def _corrupt(self, action: int) -> int:
        if self.rng.random() < self.noise_prob:
            action = (action + 3) % 6
        if self.rng.random() < self.noise_prob:
            main, steer = divmod(action, 3)
            action = 3 * main + (steer + int(self.rng.integers(1, 3))) % 3
        return action
