"""The paper's two baselines: the pilot alone (BL, Eq. 4) and the copilot alone (AI, Eq. 5)."""

import numpy as np

from blendbench.arbitrators.base import COPILOT, PILOT, Arbitrator, Decision
from blendbench.arbitrators.registry import register_arbitrator


@register_arbitrator("bl")
class SoloHuman(Arbitrator):
    """BL: the pilot flies alone, a = a_h."""

    def decide(self, pilot_action, copilot_action, q_values=None):
        return Decision(int(pilot_action), PILOT)

    @classmethod
    def decide_many(cls, arbitrators, pilot_actions, copilot_actions, q_values=None):
        return np.asarray(pilot_actions), [PILOT] * len(arbitrators)


@register_arbitrator("ai")
class SoloAI(Arbitrator):
    """AI: the copilot flies alone, a = a_r (it still cannot see the pad)."""

    def decide(self, pilot_action, copilot_action, q_values=None):
        return Decision(int(copilot_action), COPILOT)

    @classmethod
    def decide_many(cls, arbitrators, pilot_actions, copilot_actions, q_values=None):
        return np.asarray(copilot_actions), [COPILOT] * len(arbitrators)
