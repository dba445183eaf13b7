"""HoAI, human override (the paper's Eq. 6)."""

import numpy as np

from blendbench.arbitrators.base import COPILOT, PILOT, Arbitrator, Decision
from blendbench.arbitrators.registry import register_arbitrator
from blendbench.envs.lunar_lander import NO_INPUT


@register_arbitrator("hoai")
class HumanOverride(Arbitrator):
    """The pilot's action whenever it gives one; the copilot's when the pilot gives no input (a_h = 0)."""

    def decide(self, pilot_action, copilot_action, q_values=None):
        if int(pilot_action) == NO_INPUT:
            return Decision(int(copilot_action), COPILOT)
        return Decision(int(pilot_action), PILOT)

    @classmethod
    def decide_many(cls, arbitrators, pilot_actions, copilot_actions, q_values=None):
        no_input = np.asarray(pilot_actions) == NO_INPUT
        return np.where(no_input, copilot_actions, pilot_actions), [COPILOT if n else PILOT for n in no_input]
