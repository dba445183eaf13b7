"""IDA's rule: hand-made Q-values, the candidate pads, the shipped expert as Q(s, a, g)."""

import numpy as np
import pytest

from blendbench.arbitrators import make_arbitrator
from blendbench.experts.ida import InterventionalAssistance, candidate_states, goal_advantage
from blendbench.envs.lunar_lander import PAD_CHUNKS, pad_x_of_chunk
from blendbench.envs.shared_control import SharedLunarLander
from blendbench.errors import BlendbenchError
from blendbench.tasks import LANDER, TASKS


def q_preferring(copilot_goals: int, a_h: int = 1, a_r: int = 4) -> np.ndarray:
    """(9, 6): a_r beats a_h for the first `copilot_goals` pads, loses for the rest."""
    q = np.zeros((9, 6))
    q[:copilot_goals, a_r] = 1.0
    q[copilot_goals:, a_h] = 1.0
    return q


def test_the_candidates_are_the_landers_nine_pads():
    pads = LANDER.candidate_goals
    assert pads.shape == (9, 1) and np.allclose(pads[:, 0], [pad_x_of_chunk(k) for k in PAD_CHUNKS])
    states = np.arange(18, dtype=np.float64).reshape(2, 9)
    rows = candidate_states(states, pads)
    assert rows.shape == (18, 9) and np.allclose(rows[:9, 8], pads[:, 0]) and (rows[:9, :8] == states[0, :8]).all()
    assert make_arbitrator("ida").candidates is not None and TASKS["lunarreacher"].candidate_goals is None


@pytest.mark.parametrize("copilot_goals,margin,takes_copilot", [(9, 0.99, True), (8, 0.99, False), (8, 0.5, True), (5, 0.0, True), (4, 0.0, False)])
def test_the_copilot_acts_only_when_it_wins_for_enough_pads(monkeypatch, copilot_goals, margin, takes_copilot):
    q = q_preferring(copilot_goals)
    assert goal_advantage(q[None], np.array([1]), np.array([4]))[0] == pytest.approx((2 * copilot_goals - 9) / 9)
    monkeypatch.setattr(InterventionalAssistance, "expert_q_values", classmethod(lambda cls, a, states: np.repeat(q[None], len(states), 0)))
    ida = make_arbitrator({"name": "ida", "margin": margin})
    decision = ida.decide(1, 4, state=np.zeros(9))
    assert (decision.action, decision.source) == ((4, "copilot") if takes_copilot else (1, "pilot"))


def test_agreeing_proposals_stay_the_pilots_and_the_true_pad_is_never_read():
    ida = make_arbitrator("ida")
    rng = np.random.default_rng(0)
    states = rng.uniform(-0.5, 0.5, size=(64, 9))
    a_h, a_r = rng.integers(0, 6, 64), rng.integers(0, 6, 64)
    a_r[:8] = a_h[:8]
    many = [make_arbitrator("ida") for _ in range(64)]
    actions, sources = InterventionalAssistance.decide_batch(many, a_h, a_r, states=states)
    assert (actions[:8] == a_h[:8]).all() and set(sources[:8]) == {"pilot"}
    moved = states.copy()
    moved[:, 8] = rng.uniform(-0.8, 0.8, 64)
    assert np.array_equal(InterventionalAssistance.decide_batch(many, a_h, a_r, states=moved)[0], actions)
    assert [ida.decide(int(h), int(r), state=s).action for h, r, s in zip(a_h, a_r, states)] == actions.tolist()
    assert "trained_pilot" in str(ida.expert) and ida.expert_metadata["observation"] == "full"


def test_the_env_gives_it_the_state_and_bad_margins_are_one_line():
    env = SharedLunarLander(make_arbitrator("ida"))
    env.reset(seed=3)
    env.step({"pilot": 1, "copilot": 4})  # no Q-values needed: the core passes the state
    with pytest.raises(BlendbenchError, match="needs each lane's state"):
        make_arbitrator("ida").decide(1, 4)
    with pytest.raises(BlendbenchError, match="margin=2.0 is not allowed"):
        make_arbitrator({"name": "ida", "margin": 2})


def test_a_one_step_rule_that_needs_the_state_gets_it_batched_too():
    from blendbench.arbitrators import Arbitrator, Decision

    class PadSide(Arbitrator):
        needs_state = True

        def decide(self, pilot_action, copilot_action, q_values=None, state=None):
            return Decision(copilot_action if state[0] > 0 else pilot_action, "copilot" if state[0] > 0 else "pilot")

    env = SharedLunarLander(PadSide())
    env.reset(seed=1)
    _, _, _, _, infos = env.step({"pilot": 1, "copilot": 4})
    assert infos["pilot"]["source"] in ("pilot", "copilot")
