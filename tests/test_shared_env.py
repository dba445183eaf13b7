"""The shared-control PettingZoo env: the parallel API, seeding, arbitration, observations."""

import numpy as np
import pettingzoo
import pytest
from pettingzoo.test import parallel_api_test, parallel_seed_test

import blendbench  # noqa: F401
from blendbench.envs.shared_control import SharedLunarLander
from blendbench.errors import BlendbenchError

ID = "blendbench/SharedLunarLander-v0"


@pytest.mark.parametrize("copilot_obs", ["paper", "reddy"])
def test_passes_pettingzoos_parallel_api_and_seed_tests(copilot_obs):
    parallel_api_test(pettingzoo.make("parallel", ID, arbitrator="abeta", beta=0.5, copilot_obs=copilot_obs), num_cycles=1000)
    parallel_seed_test(lambda: pettingzoo.make("parallel", ID, arbitrator="abeta", beta=0.5, copilot_obs=copilot_obs))


def test_observations_hide_the_goal_from_the_copilot():
    env = SharedLunarLander("bl", copilot_obs="paper")
    obs, _ = env.reset(seed=0)
    assert obs["pilot"].shape == (9,) and obs["copilot"].shape == (7,)
    assert np.array_equal(obs["copilot"], obs["pilot"][1:8])  # no lander x, no pad x
    reddy = SharedLunarLander("bl", copilot_obs="reddy")
    obs, _ = reddy.reset(seed=0)
    assert obs["copilot"].shape == (15,)
    assert obs["copilot"][8] == 0.0 and obs["copilot"][9] == 1.0  # pad masked; no input (0) before any step
    obs, *_ = reddy.step({"pilot": 4, "copilot": 0})
    assert obs["copilot"][9 + 4] == 1.0 and obs["copilot"][9:].sum() == 1.0
    assert reddy.copilot_observation(2)[9 + 2] == 1.0


def test_infos_say_what_was_executed_and_by_whom():
    env = SharedLunarLander("hoai")
    env.reset(seed=0)
    *_, infos = env.step({"pilot": 0, "copilot": 3})
    assert infos["pilot"]["executed_action"] == 3 and infos["pilot"]["source"] == "copilot"
    *_, infos = env.step({"pilot": 2, "copilot": 3})
    assert infos["copilot"]["executed_action"] == 2 and infos["copilot"]["source"] == "pilot"
    assert infos["pilot"]["pilot_action"] == 2 and infos["pilot"]["copilot_action"] == 3


def test_both_agents_get_the_team_reward_and_the_episode_ends_for_both():
    env = SharedLunarLander("ai")
    env.reset(seed=0)
    while env.agents:
        _, rewards, terms, truncs, infos = env.step({"pilot": 0, "copilot": 0})
        assert rewards["pilot"] == rewards["copilot"]
    assert terms["pilot"] and terms["copilot"] and infos["pilot"]["outcome"] == "crash"


def test_arbitrator_data_and_q_values_are_in_infos():
    env = SharedLunarLander("qblend", alpha=0.3)
    env.reset(seed=0)
    q = np.arange(6, dtype=np.float32)
    *_, infos = env.step({"pilot": 0, "copilot": 5}, q_values=q)
    assert infos["pilot"]["alpha"] == 0.3 and np.array_equal(infos["pilot"]["q_values"], q)
    with pytest.raises(BlendbenchError, match="Q-values"):
        env.step({"pilot": 0, "copilot": 5})


def test_same_seed_same_coin_tosses():
    runs = []
    for _ in range(2):
        env = SharedLunarLander("abeta", beta=0.5)
        env.reset(seed=11)
        runs.append([env.step({"pilot": 0, "copilot": 3})[4]["pilot"]["source"] for _ in range(30)])
    assert runs[0] == runs[1] and len(set(runs[0])) == 2


@pytest.mark.parametrize("actions", [{"pilot": 7, "copilot": 0}, {"pilot": 0, "copilot": -1}, {"pilot": 0}])
def test_bad_actions_are_refused(actions):
    env = SharedLunarLander("bl")
    env.reset(seed=0)
    with pytest.raises(BlendbenchError):
        env.step(actions)


def test_unknown_copilot_view_is_refused():
    with pytest.raises(BlendbenchError, match="unknown copilot observation 'x': allowed are paper, reddy"):
        SharedLunarLander("bl", copilot_obs="x")
