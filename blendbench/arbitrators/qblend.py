"""Reddy et al.'s Q-value blending ("control sharing") with tolerance α.

As in `co_build_act` of Reddy's public code: shift the copilot's Q-values so
their minimum is 0, call an action acceptable when Q'(a) >= (1 - α) Q'(a*), and
execute the acceptable action most like the pilot's, tried in this order:
the pilot's action; the pilot's main engine with the copilot's steering; the
copilot's main engine with the pilot's steering; the copilot's best action a*.
α = 1 always keeps the pilot's action; α = 0 keeps only actions tied with the best.
(Reddy's code subtracted the batch's minimum, correct only at batch size 1; here
each row is shifted by its own minimum.)
"""

import numpy as np

from blendbench.arbitrators.base import BLEND, COPILOT, PILOT, Arbitrator
from blendbench.arbitrators.registry import register_arbitrator
from blendbench.settings import UNIT


def q_blend(q_values: np.ndarray, pilot_actions: np.ndarray, alpha: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The rule for N rows at once: `(actions (N,), sources (N,) as PILOT / BLEND / COPILOT)`."""
    q = np.asarray(q_values, dtype=np.float64)
    q = q - q.min(axis=1, keepdims=True)
    rows = np.arange(len(q))
    best = q.argmax(axis=1)
    threshold = (1.0 - alpha) * q[rows, best]
    main_h, steer_h = np.divmod(np.asarray(pilot_actions), 3)
    main_r, steer_r = np.divmod(best, 3)
    candidates = np.stack([3 * main_h + steer_h, 3 * main_h + steer_r, 3 * main_r + steer_h], axis=1)
    acceptable = q[rows[:, None], candidates] >= threshold[:, None]
    first = acceptable.argmax(axis=1)
    found = acceptable.any(axis=1)
    actions = np.where(found, candidates[rows, first], best)
    sources = np.where(found & (first == 0), PILOT, np.where(actions == best, COPILOT, BLEND))
    return actions, sources


@register_arbitrator("qblend")
class QValueBlending(Arbitrator):
    """Keep the pilot's action unless the copilot's Q-values say it is too much worse than the best."""

    needs_q_values = True

    settings = {"alpha": UNIT}

    def __init__(self, alpha: float = 0.5):
        super().__init__()
        self.alpha = self.setting("alpha", alpha)

    @classmethod
    def decide_batch(cls, arbitrators, pilot_actions, copilot_actions, q_values=None):
        """(The core has checked that `q_values` is there: `needs_q_values`.)"""
        actions, sources = q_blend(q_values, pilot_actions, np.array([a.alpha for a in arbitrators]))
        return actions, sources.tolist()

    def params(self):
        return {"alpha": self.alpha}
