"""The paper's two baselines: the pilot alone (BL, Eq. 4) and the copilot alone (AI, Eq. 5)."""

from blendbench.actions import ACTION_SPACES
from blendbench.arbitrators.base import COPILOT, PILOT, Arbitrator
from blendbench.arbitrators.registry import register_arbitrator


@register_arbitrator("bl")
class SoloHuman(Arbitrator):
    """BL: the pilot flies alone, a = a_h."""

    action_spaces = ACTION_SPACES

    @classmethod
    def decide_batch(cls, arbitrators, pilot_actions, copilot_actions, q_values=None):
        return pilot_actions, [PILOT] * len(arbitrators)


@register_arbitrator("ai")
class SoloAI(Arbitrator):
    """AI: the copilot flies alone, a = a_r (it still cannot see the goal)."""

    action_spaces = ACTION_SPACES

    @classmethod
    def decide_batch(cls, arbitrators, pilot_actions, copilot_actions, q_values=None):
        return copilot_actions, [COPILOT] * len(arbitrators)
