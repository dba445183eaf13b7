"""Aβ, probabilistic policy blending (the paper's Eq. 1 and 7)."""

from blendbench.arbitrators.base import COPILOT, PILOT, Arbitrator, Decision, check_unit_interval
from blendbench.arbitrators.registry import register_arbitrator


@register_arbitrator("abeta")
class ProbabilisticBlending(Arbitrator):
    """Execute the copilot's action with probability β, else the pilot's.

    One coin is tossed every step, whether or not the two proposals agree, so the
    copilot share of an episode estimates β. β = 0 is `bl`, β = 1 is `ai`.
    """

    def __init__(self, beta: float = 0.5):
        super().__init__()
        self.beta = check_unit_interval("beta", beta)

    def decide(self, pilot_action, copilot_action, q_values=None):
        if self.rng.random() < self.beta:
            return Decision(int(copilot_action), COPILOT)
        return Decision(int(pilot_action), PILOT)

    def params(self):
        return {"beta": self.beta}
