"""Linear policy blending (Dragan & Srinivasa 2013) for continuous commands."""

import numpy as np

from blendbench.actions import CONTINUOUS
from blendbench.arbitrators.base import BLEND, Arbitrator
from blendbench.arbitrators.registry import register_arbitrator
from blendbench.settings import UNIT


@register_arbitrator("blend")
class LinearBlending(Arbitrator):
    """a = (1 - β)·a_h + β·a_r, every step, on the whole [main, lateral] command.

    The blend of two commands in [-1, 1]^2 stays in it. β = 0 is `bl`, β = 1 is
    `ai`; every step's source is `blend` (both shaped the command). Where Aβ
    tosses a coin between the two commands, this averages them: two commands
    that disagree (steer left, steer right) average to a weaker one, or to none.
    """

    action_spaces = (CONTINUOUS,)

    settings = {"beta": UNIT}

    def __init__(self, beta: float = 0.5):
        super().__init__()
        self.beta = self.setting("beta", beta)

    @classmethod
    def decide_batch(cls, arbitrators, pilot_actions, copilot_actions, q_values=None):
        beta = np.array([[a.beta] for a in arbitrators])
        return (1.0 - beta) * pilot_actions + beta * copilot_actions, [BLEND] * len(arbitrators)

    def params(self):
        return {"beta": self.beta}

