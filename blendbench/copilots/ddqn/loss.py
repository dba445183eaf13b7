"""Double DQN's loss and target copies on plain tensors: torchrl's `DQNLoss(double_dqn=True)` and `HardUpdate`, bit for bit.

Why not DQNLoss itself: at these networks' sizes (a few thousand weights) its
TensorDict plumbing, three functional calls an update through `to_module`,
costs several times the arithmetic: 47% of a fast-preset run against 5% for
the layers themselves (benchmarks/results/profile_fast.txt). This module does
the same arithmetic, the same operations in the same order, with the networks
called directly (their layers' own `F.linear` and `F.relu`, without
`nn.Module`'s call machinery), so the losses, gradients and trained weights
are DQNLoss's to the bit (tests/test_double_dqn.py). With Q the online network and Q' the target:

    a* = argmax_a Q(s', a)                                  (the online network picks)
    y  = r + γ^k (1 - terminated) Q'(s', a*)               (the target network values; k = `steps_to_next_obs`, else 1)
    loss = mean(ℓ(Q(s, a), y))                              ℓ: MSE (`l2`) or Huber (`smooth_l1`)

It also writes DQNLoss's `td_error`, (Q(s, a) - y)², into the minibatch (what
prioritized replay reads) and weighs the mean by a `priority_weight`, if any.
"""

from __future__ import annotations

import copy

import torch
import torch.nn.functional as F
from tensordict import TensorDictBase
from torch import nn

DISTANCES = {"l2": F.mse_loss, "smooth_l1": F.smooth_l1_loss}  # torchrl's names (settings.LOSSES)


class DoubleDQNLoss(nn.Module):
    """The online `network`, its target copy, and the TD loss of a replay minibatch (the module's `forward`)."""

    def __init__(self, network: nn.Module, loss_function: str, gamma: float, target_update_interval: int):
        super().__init__()
        self.network = network
        self.target_network = copy.deepcopy(network).requires_grad_(False)
        self.online_layers, self.target_layers = linear_layers(network), linear_layers(self.target_network)
        self.register_buffer("gamma", torch.tensor(gamma))
        self.distance = DISTANCES[loss_function]
        self.target_update_interval = target_update_interval
        self.updates_since_copy = 0

    def forward(self, batch: TensorDictBase) -> torch.Tensor:
        """The mean TD loss of `batch` (replay.py's frames); its `td_error` is written into it."""
        q = q_values(self.online_layers, batch["observation"])
        predicted = q.gather(-1, batch["action"].unsqueeze(-1)).squeeze(-1)
        target = self.td_target(batch).squeeze(-1)
        with torch.no_grad():
            batch.set("td_error", (predicted - target).pow(2).unsqueeze(-1))
        loss = self.distance(predicted, target, reduction="none")
        weights = batch.get("priority_weight", None)
        return loss.mean() if weights is None else (loss * weights).sum() / weights.sum()

    @torch.no_grad()
    def td_target(self, batch: TensorDictBase) -> torch.Tensor:
        """y, (B, 1): the online network picks the next action, the target network values it."""
        next_observation, reward = batch["next", "observation"], batch["next", "reward"]
        next_action = q_values(self.online_layers, next_observation).argmax(-1, keepdim=True)
        next_value = q_values(self.target_layers, next_observation).gather(-1, next_action)
        gamma = self.gamma
        steps = batch.get("steps_to_next_obs", None)  # n-step frames (replay.py)
        if steps is not None:
            gamma = gamma ** steps.view_as(reward)
        not_terminated = (~batch["next", "terminated"]).int()
        return reward + gamma * not_terminated * next_value

    def step_target(self) -> None:
        """Count an update; copy the online weights to the target as HardUpdate does: on every (interval + 1)-th call."""
        if self.updates_since_copy == self.target_update_interval:
            self.target_network.load_state_dict(self.network.state_dict())
            self.updates_since_copy = 0
        else:
            self.updates_since_copy += 1


def linear_layers(network: nn.Sequential) -> list[tuple[torch.Tensor, torch.Tensor]]:
    """The (weight, bias) of each layer of a `network.make_network` network: Linear layers with a ReLU between each two."""
    linears = [m for m in network if isinstance(m, nn.Linear)]
    expected = [nn.Linear, nn.ReLU] * (len(linears) - 1) + [nn.Linear]
    if [type(m) for m in network] != expected:
        raise ValueError(f"DoubleDQNLoss needs Linear layers with a ReLU between each two, not {network}")
    return [(m.weight, m.bias) for m in linears]


def q_values(layers: list[tuple[torch.Tensor, torch.Tensor]], observation: torch.Tensor) -> torch.Tensor:
    """The network's forward pass, call for call what nn.Sequential runs (so the same bits), ~25% cheaper at these sizes."""
    x = observation
    for i, (weight, bias) in enumerate(layers):
        x = F.linear(x, weight, bias)
        if i < len(layers) - 1:
            x = F.relu(x)
    return x
