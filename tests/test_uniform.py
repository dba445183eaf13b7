"""`Registered.uniform` gives the values `self.rng.random()` would, across its blocks and after the generator is replaced."""

import numpy as np

from blendbench.arbitrators import make_arbitrator
from blendbench.registry import UNIFORM_BLOCK


def test_uniform_gives_the_generators_per_call_values():
    drawn, reference = make_arbitrator({"name": "abeta", "beta": 0.5}), np.random.default_rng(7)
    drawn.start_episode(7)
    values = [drawn.uniform() for _ in range(2 * UNIFORM_BLOCK + 3)]
    assert values == [reference.random() for _ in values]
    drawn.rng = np.random.default_rng(8)  # a new generator: its own values from the first
    assert [drawn.uniform() for _ in range(5)] == np.random.default_rng(8).random(5).tolist()
