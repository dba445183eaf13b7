"""double_dqn.py against torchrl: the same losses, TD errors, gradients and target copies as DQNLoss and HardUpdate, to the bit."""

import copy
from pathlib import Path

import pytest
import torch
from tensordict import TensorDict
from torchrl.data import Categorical
from torchrl.modules import QValueActor
from torchrl.objectives import DQNLoss, HardUpdate

from blendbench.copilots.ddqn.loss import DoubleDQNLoss
from blendbench.copilots.ddqn.state import restore
from blendbench.networks.network import make_network

ASSETS = Path(__file__).resolve().parents[1] / "blendbench" / "assets"


def torchrl_loss(network, loss_function="l2", gamma=0.99, interval=3):
    """The loss blendbench trained with before ddqn/loss.py: DQNLoss(double_dqn=True) and its HardUpdate."""
    actor = QValueActor(network, in_keys=["observation"], spec=Categorical(6))
    loss = DQNLoss(actor, loss_function=loss_function, delay_value=True, double_dqn=True)
    loss.make_value_estimator(gamma=gamma)
    return loss, HardUpdate(loss, value_network_update_interval=interval)


def replay_batch(generator, n=32, size=7, n_steps=False, weights=False):
    """A minibatch shaped like the replay buffer's (ddqn/replay.py), optionally with n-step frames and priority weights."""
    batch = TensorDict(
        {
            "observation": torch.randn(n, size, generator=generator),
            "action": torch.randint(0, 6, (n,), generator=generator),
            "next": {
                "observation": torch.randn(n, size, generator=generator),
                "reward": torch.randn(n, 1, generator=generator),
                "done": torch.rand(n, 1, generator=generator) < 0.2,
                "terminated": torch.rand(n, 1, generator=generator) < 0.1,
            },
        },
        batch_size=[n],
    )
    if n_steps:
        batch["steps_to_next_obs"] = torch.randint(1, 4, (n, 1), generator=generator)
    if weights:
        batch["priority_weight"] = torch.rand(n, generator=generator) + 0.1
    return batch


@pytest.mark.parametrize(
    "loss_function, n_steps, weights",
    [("l2", False, False), ("smooth_l1", False, False), ("smooth_l1", True, False), ("l2", True, True)],
)
def test_adam_training_on_the_same_minibatches_gives_torchrl_s_weights_bit_for_bit(loss_function, n_steps, weights):
    torch.manual_seed(0)
    network = make_network(15, [64, 64])
    ours = DoubleDQNLoss(copy.deepcopy(network), loss_function, 0.99, target_update_interval=3)
    theirs, hard_update = torchrl_loss(network, loss_function, 0.99, interval=3)
    our_adam = torch.optim.Adam(ours.network.parameters(), lr=0.01, fused=True)
    their_adam = torch.optim.Adam(theirs.parameters(), lr=0.01, fused=True)
    generator = torch.Generator().manual_seed(1)
    for step in range(14):  # the target is copied after updates 4, 8 and 12: the online weights move away from it in between
        batch = replay_batch(generator, size=15, n_steps=n_steps, weights=weights)
        our_batch, their_batch = batch.clone(), batch.clone()
        our_adam.zero_grad(), their_adam.zero_grad()
        our_loss, their_loss = ours(our_batch), theirs(their_batch)["loss"]
        assert torch.equal(our_loss, their_loss), f"update {step}: loss {our_loss} != {their_loss}"
        assert torch.equal(our_batch["td_error"], their_batch["td_error"]), f"update {step}: td_error"
        our_loss.backward(), their_loss.backward()
        for mine, its in zip(ours.network.parameters(), network.parameters(), strict=True):
            assert torch.equal(mine.grad, its.grad), f"update {step}: gradients differ"
        our_adam.step(), their_adam.step()
        ours.step_target(), hard_update.step()
    their_target = theirs.target_value_network_params.flatten_keys(".").values()
    assert all(torch.equal(a, b) for a, b in zip(ours.target_network.state_dict().values(), their_target, strict=True))
    assert not torch.equal(ours.target_network[0].weight, ours.network[0].weight), "the online weights never left the target"


def test_the_target_is_copied_on_hard_update_s_schedule():
    loss = DoubleDQNLoss(make_network(7), "l2", 0.99, target_update_interval=2)
    copies = []
    for step in range(9):
        with torch.no_grad():
            loss.network[0].weight += 1.0
        loss.step_target()
        copies.append(torch.equal(loss.target_network[0].weight, loss.network[0].weight))
    assert copies == [False, False, True] * 3  # HardUpdate counts to the interval, then copies: every 3rd call here


def test_a_training_state_written_with_dqnloss_s_keys_resumes_into_double_dqn_loss():
    state = torch.load(ASSETS / "paper_copilot.state.pt", map_location="cpu", weights_only=True)
    assert any(key.startswith("value_network_params.") for key in state["loss"]), "the shipped state is in DQNLoss's keys"
    loss = DoubleDQNLoss(make_network(7), "l2", 0.99, target_update_interval=250)
    optimizer = torch.optim.Adam(loss.network.parameters(), lr=1e-3, fused=True)
    log, best = restore(state, loss, optimizer)
    online = [v for k, v in state["loss"].items() if k.startswith("value_network_params.")]
    target = [v for k, v in state["loss"].items() if k.startswith("target_value_network_params.")]
    assert all(torch.equal(a, b) for a, b in zip(loss.network.state_dict().values(), online, strict=True))
    assert all(torch.equal(a, b) for a, b in zip(loss.target_network.state_dict().values(), target, strict=True))
    assert log.env_steps == state["log"]["env_steps"] > 0 and best is not None
