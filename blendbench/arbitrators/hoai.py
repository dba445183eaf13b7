"""HoAI, human override (the paper's Eq. 6)."""

import numpy as np

from blendbench.actions import NO_INPUT
from blendbench.arbitrators.base import COPILOT, PILOT, Arbitrator
from blendbench.arbitrators.registry import register_arbitrator


@register_arbitrator("hoai")
class HumanOverride(Arbitrator):
    """The pilot's action whenever it gives one; the copilot's when the pilot gives no input (a_h = 0)."""

    @classmethod
    def decide_batch(cls, arbitrators, pilot_actions, copilot_actions, q_values=None):
        no_input = pilot_actions == NO_INPUT
        return np.where(no_input, copilot_actions, pilot_actions), [COPILOT if n else PILOT for n in no_input.tolist()]
