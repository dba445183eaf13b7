"""IDA, interventional assistance (McMahan et al., NeurIPS 2024) on the discrete lander.

The copilot (goal-blind) intervenes only when its action is better than the
pilot's for most candidate goals: with a goal-conditioned expert Q(s, a, g),

    T(s, a_r, a_h) = mean over g of sign(Q(s, a_r, g) - Q(s, a_h, g)),

the copilot's action a_r is executed when T > margin, else the pilot's a_h.
The candidate goals are the lander's 9 pad positions, x in {-0.8, -0.6, ..., 0.8}.

The expert is blendbench's trained pilot (`blendbench-train agent=trained_pilot`,
`pilots/trained.py`): a DDQN over the 9-value state whose last value is the
pad's x, trained on the real terrain with random pads, so Q(s, a, g) is its
Q-values with obs[8] set to g; no other network is needed. The true pad in the
state is never read: it is overwritten by each candidate.

Default margin 0.99, the default of IDA's `InterventionFunction`
(bmcmahan2016/IDA, intervention/functions.py): with 9 goals, T takes values in
steps of 1/9, so the copilot acts only when all 9 pads prefer its action.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from blendbench.arbitrators.base import COPILOT, PILOT, Arbitrator
from blendbench.arbitrators.registry import register_arbitrator
from blendbench.errors import BlendbenchError

# the pad centres of envs/lunar_lander.py's 9 inner chunks, (2k - 10) / 10 (not imported: envs imports arbitrators; tests/test_ida.py checks they agree)
CANDIDATE_PADS = np.array([(2 * k - 10) / 10 for k in range(1, 10)])
PAD_INDEX = 8  # the state's pad x


def goal_advantage(q: np.ndarray, pilot_actions: np.ndarray, copilot_actions: np.ndarray) -> np.ndarray:
    """T for each row of `q` (N, goals, 6): the mean over goals of sign(Q(a_r) - Q(a_h))."""
    rows = np.arange(len(q))
    diff = q[rows, :, copilot_actions] - q[rows, :, pilot_actions]
    return np.sign(diff).mean(axis=1)


def candidate_states(states: np.ndarray, goals: np.ndarray = CANDIDATE_PADS) -> np.ndarray:
    """(N * goals, 9): each state once per candidate pad, the pad's x replaced."""
    repeated = np.repeat(np.asarray(states, dtype=np.float64), len(goals), axis=0)
    repeated[:, PAD_INDEX] = np.tile(goals, len(states))
    return repeated


@register_arbitrator("ida")
class InterventionalAssistance(Arbitrator):
    """The copilot's action when it beats the pilot's for the candidate pads (T > margin), else the pilot's."""

    needs_state = True

    def __init__(self, margin: float = 0.99, expert: str | None = None):
        super().__init__()
        try:
            self.margin = float(margin)
        except (TypeError, ValueError):
            raise BlendbenchError(f"margin={margin!r} is not allowed: margin must be a number in [-1, 1]") from None
        if not -1.0 <= self.margin <= 1.0:
            raise BlendbenchError(f"margin={self.margin} is not allowed: T lies in [-1, 1], so margin must too")
        from blendbench.pilots.trained import SHIPPED, _load

        self.expert = Path(expert).resolve() if expert else SHIPPED
        self._layers, self.expert_metadata = _load(self.expert)

    @classmethod
    def expert_q_values(cls, arbitrator: InterventionalAssistance, states: np.ndarray) -> np.ndarray:
        """Q(s, a, g) for every row and candidate pad: (N, 9 pads, 6)."""
        from blendbench.networks.network import forward

        q = forward(arbitrator._layers, candidate_states(states))
        return q.reshape(len(states), len(CANDIDATE_PADS), -1)

    @classmethod
    def decide_batch(cls, arbitrators, pilot_actions, copilot_actions, q_values=None, states=None):
        """One expert forward pass for all lanes (they share the expert in a condition)."""
        q = cls.expert_q_values(arbitrators[0], states)
        if any(a._layers is not arbitrators[0]._layers for a in arbitrators):
            q = np.concatenate([cls.expert_q_values(a, s[None]) for a, s in zip(arbitrators, states)])
        margins = np.array([a.margin for a in arbitrators])
        intervene = goal_advantage(q, np.asarray(pilot_actions), np.asarray(copilot_actions)) > margins
        return np.where(intervene, copilot_actions, pilot_actions), [COPILOT if i else PILOT for i in intervene.tolist()]

    def params(self):
        return {"margin": self.margin}
