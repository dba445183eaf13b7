"""Aβ, probabilistic policy blending (the paper's Eq. 1 and 7)."""

from blendbench.actions import ACTION_SPACES
from blendbench.arbitrators.base import COPILOT, PILOT, Arbitrator, select
from blendbench.arbitrators.registry import register_arbitrator
from blendbench.settings import UNIT


@register_arbitrator("abeta")
class ProbabilisticBlending(Arbitrator):
    """Execute the copilot's action with probability β, else the pilot's.

    One coin is tossed every step, whether or not the two proposals agree, so the
    copilot share of an episode estimates β. β = 0 is `bl`, β = 1 is `ai`.
    On continuous commands the coin picks one whole command (`blend` mixes them).
    """

    action_spaces = ACTION_SPACES
    settings = {"beta": UNIT}

    def __init__(self, beta: float = 0.5):
        super().__init__()
        self.beta = self.setting("beta", beta)

    @classmethod
    def decide_batch(cls, arbitrators, pilot_actions, copilot_actions, q_values=None):
        coins = [a.uniform() < a.beta for a in arbitrators]  # each episode's own coin stream
        return select(coins, copilot_actions, pilot_actions), [COPILOT if c else PILOT for c in coins]

    def params(self):
        return {"beta": self.beta}
