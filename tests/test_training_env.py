"""The landers the DDQN agents train on, as the torchrl env that torchrl's Collector runs."""

import numpy as np
import pytest
import torch
from torchrl.envs.utils import check_env_specs

from blendbench.copilots.ddqn.lanes import TrainingLanes
from blendbench.envs.lunar_lander import BlendLunarLander
from blendbench.envs.observations import copilot_views

LAGGY = {"name": "laggy", "base": "optimal", "lag_prob": 0.8}
VIEWS = {"paper": None, "full": None, "reddy": LAGGY}


@pytest.mark.parametrize("view", sorted(VIEWS))
def test_the_lanes_meet_torchrls_env_contract(view):
    check_env_specs(TrainingLanes(view, 3, seed=0, flat=view == "paper", pilot=VIEWS[view]))


@pytest.mark.parametrize("view", sorted(VIEWS))
def test_an_ended_episodes_last_frame_keeps_its_own_next_observation(view):
    """The frame that ends an episode holds the state it ended in (what a timeout bootstraps from), not the next episode's first."""
    lanes = TrainingLanes(view, 2, seed=0, flat=view == "paper", pilot=VIEWS[view])
    rollout = lanes.rollout(300, break_when_any_done=False)
    lane, t = (int(i[0]) for i in torch.nonzero(rollout["next", "done"][:, :-1, 0], as_tuple=True))
    ended_in, next_start = rollout["next", "observation"][lane, t], rollout["observation"][lane, t + 1]
    assert not torch.equal(ended_in, next_start)
    assert rollout["next", "episode_return"][lane, t].item() != 0.0 and rollout["episode_return"][lane, t + 1].item() == 0.0


def test_lane_i_replays_a_lander_reset_with_seed_plus_i():
    lanes = TrainingLanes("paper", 3, seed=5, flat=True)
    rollout = lanes.rollout(20, policy=lambda td: td.set("action", torch.tensor([2, 0, 4])))
    lander = BlendLunarLander(flat=True)
    state, _ = lander.reset(seed=5 + 2)
    for _ in range(20):
        state, *_ = lander.step(4)
    expected = copilot_views("paper", state[None], [0])[0].astype(np.float32)
    assert np.array_equal(rollout["next", "observation"][2, -1].numpy(), expected)


def test_a_reset_that_flags_no_lane_changes_nothing():
    lanes = TrainingLanes("reddy", 2, seed=0, flat=False, pilot=LAGGY)
    first = lanes.reset()
    again = lanes.reset(first.set("_reset", torch.zeros(2, 1, dtype=torch.bool)))
    assert torch.equal(again["observation"], first["observation"])
