"""HoAI, human override (the paper's Eq. 6)."""

import numpy as np

from blendbench.actions import ACTION_SPACES, NO_INPUT
from blendbench.arbitrators.base import COPILOT, PILOT, Arbitrator, select
from blendbench.arbitrators.registry import register_arbitrator
from blendbench.settings import number_in


@register_arbitrator("hoai")
class HumanOverride(Arbitrator):
    """The pilot's action whenever it gives one; the copilot's when the pilot gives no input.

    Discrete: no input is action 0 (a_h = 0). Continuous: no input is a command
    inside the dead band, max(|main|, |lateral|) <= `deadband` (0.1 by default:
    a keyboard with no key held gives (0, 0); a stick resting near its centre
    stays inside). A pilot's explicit "main off" (main = -1) is an input.
    """

    action_spaces = ACTION_SPACES

    settings = {"deadband": number_in(0.0, 0.5, open_high=True, why="(the side engines fire above 0.5)")}

    def __init__(self, deadband: float = 0.1):
        super().__init__()
        self.deadband = self.setting("deadband", deadband)

    @classmethod
    def decide_batch(cls, arbitrators, pilot_actions, copilot_actions, q_values=None):
        if pilot_actions.ndim == 1:
            no_input = pilot_actions == NO_INPUT
        else:
            no_input = np.abs(pilot_actions).max(axis=1) <= np.array([a.deadband for a in arbitrators])
        return select(no_input, copilot_actions, pilot_actions), [COPILOT if n else PILOT for n in no_input.tolist()]
