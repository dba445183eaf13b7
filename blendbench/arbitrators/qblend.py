"""Reddy et al.'s Q-value blending ("control sharing") with tolerance α.

As in `co_build_act` of Reddy's public code: shift the copilot's Q-values so
their minimum is 0, call an action acceptable when Q'(a) >= (1 - α) Q'(a*), and
execute the acceptable action most like the pilot's, tried in this order:
the pilot's action; the pilot's main engine with the copilot's steering; the
copilot's main engine with the pilot's steering; the copilot's best action a*.
α = 1 always keeps the pilot's action; α = 0 keeps only actions tied with the best.
"""

import numpy as np

from blendbench.arbitrators.base import BLEND, COPILOT, PILOT, Arbitrator, Decision, check_unit_interval
from blendbench.arbitrators.registry import register_arbitrator
from blendbench.envs.lunar_lander import N_ACTIONS, split_action
from blendbench.errors import BlendbenchError


@register_arbitrator("qblend")
class QValueBlending(Arbitrator):
    """Keep the pilot's action unless the copilot's Q-values say it is too much worse than the best."""

    needs_q_values = True

    def __init__(self, alpha: float = 0.5):
        super().__init__()
        self.alpha = check_unit_interval("alpha", alpha)

    def decide(self, pilot_action, copilot_action, q_values=None):
        if q_values is None or np.shape(q_values) != (N_ACTIONS,):
            raise BlendbenchError(f"qblend needs the copilot's {N_ACTIONS} Q-values every step, got {q_values!r}")
        q = np.asarray(q_values, dtype=np.float64)
        q = q - q.min()
        best = int(np.argmax(q))
        threshold = (1.0 - self.alpha) * q[best]
        main_h, steer_h = split_action(pilot_action)
        main_r, steer_r = split_action(best)
        candidates = ((3 * main_h + steer_h, PILOT), (3 * main_h + steer_r, BLEND), (3 * main_r + steer_h, BLEND))
        for action, source in candidates:
            if q[action] >= threshold:
                if source == BLEND and action == best:
                    source = COPILOT  # the "blend" is the copilot's own action
                return Decision(action, source)
        return Decision(best, COPILOT)

    def params(self):
        return {"alpha": self.alpha}
