"""The pilot interface: a (simulated or real) person proposing an action from the full state."""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import ClassVar

import numpy as np

from blendbench.registry import Registered, Registry


class Pilot(Registered, ABC):
    """Proposes one of the 6 actions each step from the pilot's 9-value observation (pad included).

    Stochastic pilots draw only from `self.rng`, which `reset(seed)` seeds at the
    start of every episode, so an episode seed fixes every choice they make.
    """

    needs_window: ClassVar[bool] = False  # True: a person flies it; call attach(env) first and close() after

    @abstractmethod
    def act(self, observation: np.ndarray) -> int:
        """The action this pilot proposes for `observation`."""

    @classmethod
    def act_many(cls, pilots, observations: np.ndarray) -> np.ndarray:
        """Each pilot's action for its row of `observations` (N, 9), for envs stepped in lockstep.

        Subclasses may vectorise it; the result must equal calling `act` on each, in order.
        """
        return np.array([p.act(o) for p, o in zip(pilots, observations)], dtype=np.int64)


pilot_registry: Registry[Pilot] = Registry("pilot", "blendbench.pilots")
register_pilot = pilot_registry.register
