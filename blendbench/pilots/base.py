"""The pilot interface: a (simulated or real) person proposing an action from the full state.

A pilot writes its rule once, in either form: `act_batch(pilots, observations)`,
a class method over N lanes (one pilot instance a lane, each with its own
random stream and state; the built-in simulated pilots write this one), or
`act(observation)`, one step of one lane (a person at the keyboard, a replay,
a third-party pilot). The base class derives the other.
"""

from __future__ import annotations

from typing import ClassVar

import numpy as np

from blendbench.errors import BlendbenchError
from blendbench.registry import Registered, Registry


class Pilot(Registered):
    """Proposes one of the 6 actions each step from the pilot's 9-value observation (pad included).

    Stochastic pilots draw only from `self.rng`, which is seeded at the start of
    every episode, before the `reset(seed)` hook runs, so an episode seed fixes
    every choice they make.
    """

    needs_window: ClassVar[bool] = False  # True: a person flies it; call attach(env) first and close() after

    def act(self, observation: np.ndarray) -> int:
        """The action this pilot proposes for `observation` (derived from `act_batch` unless a subclass writes it)."""
        if type(self).act_batch.__func__ is Pilot.act_batch.__func__:
            raise BlendbenchError(f"pilot {type(self).__name__} writes neither act nor act_batch: write one of them")
        return int(type(self).act_batch([self], np.asarray(observation)[None])[0])

    @classmethod
    def act_batch(cls, pilots, observations: np.ndarray) -> np.ndarray:
        """Each lane's action, (N,) int64: lane i is `pilots[i]` seeing row i of `observations` (N, 9).

        Derived from `act` unless a subclass writes it; the result must equal calling `act` on each, in order.
        """
        if cls.act is Pilot.act:
            raise BlendbenchError(f"pilot {cls.__name__} writes neither act nor act_batch: write one of them")
        return np.array([p.act(o) for p, o in zip(pilots, observations)], dtype=np.int64)


# built-in pilots that live above this package, imported when first named
ABOVE = {"recorded": "blendbench.study.recorded_pilot:RecordedPilot"}
pilot_registry: Registry[Pilot] = Registry("pilot", "blendbench.pilots", ABOVE)
register_pilot = pilot_registry.register
