"""The arbitrator interface: given both proposals, decide the executed action."""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from blendbench.errors import BlendbenchError
from blendbench.registry import Registered

PILOT, COPILOT, BLEND = "pilot", "copilot", "blend"
SOURCES = (PILOT, COPILOT, BLEND)


@dataclass(frozen=True)
class Decision:
    """The executed action and where it came from.

    `source` is `pilot` or `copilot` when one side's proposal is executed as it is
    (whether or not the two agreed), and `blend` when the action combines parts of
    both (Reddy's Q-value blending can keep the pilot's main engine and take the
    copilot's steering).
    """

    action: int
    source: str


class Arbitrator(Registered, ABC):
    """Decides, every step, which action the system executes.

    Subclasses implement `decide`. An arbitrator that reads the copilot's Q-values
    sets `needs_q_values = True`; the env then refuses to step without them.
    Randomised arbitrators draw only from `self.rng`, which `reset(seed)` seeds
    at the start of every episode.
    """

    needs_q_values: ClassVar[bool] = False

    @abstractmethod
    def decide(self, pilot_action: int, copilot_action: int, q_values: np.ndarray | None = None) -> Decision:
        """Return the executed action for this step."""

    @classmethod
    def decide_many(cls, arbitrators, pilot_actions, copilot_actions, q_values=None) -> tuple[np.ndarray, list[str]]:
        """Each arbitrator's decision for its row: `(actions (N,), sources)`.

        For N envs stepped in lockstep, each with its own arbitrator of this class
        (and its own random stream). Subclasses may vectorise it; the result must
        equal calling `decide` on each, in order.
        """
        decisions = [
            a.decide(int(h), int(r), None if q_values is None else q_values[i])
            for i, (a, h, r) in enumerate(zip(arbitrators, pilot_actions, copilot_actions))
        ]
        return np.array([d.action for d in decisions]), [d.source for d in decisions]

    def params(self) -> dict[str, float]:
        """The arbitrator's own parameters (beta, alpha), for infos, tables and recordings."""
        return {}

    def __repr__(self) -> str:
        args = ", ".join(f"{k}={v}" for k, v in self.params().items())
        return f"{type(self).__name__}({args})"


def check_unit_interval(name: str, value: float) -> float:
    """`value` as a float if it lies in [0, 1], else a one-line error naming it."""
    try:
        value = float(value)
    except (TypeError, ValueError):
        raise BlendbenchError(f"{name}={value!r} is not allowed: {name} must be a number in [0, 1]") from None
    if not 0.0 <= value <= 1.0:
        raise BlendbenchError(f"{name}={value} is not allowed: {name} must be in [0, 1]")
    return value
