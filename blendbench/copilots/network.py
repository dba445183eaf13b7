"""The paper's copilot network: fully connected 32-64-32-16 ReLU, a linear output of 6 Q-values."""

from __future__ import annotations

from torch import nn

from blendbench.envs.lunar_lander import N_ACTIONS

HIDDEN = (32, 64, 32, 16)  # Singh & Heard 2023, Sec. III-B-1


def layer_sizes(in_features: int) -> list[int]:
    """Every layer's width, input and output included: [in_features, 32, 64, 32, 16, 6]."""
    return [in_features, *HIDDEN, N_ACTIONS]


def make_network(in_features: int) -> nn.Sequential:
    """The Q-network for an observation of `in_features` values (7 for the "paper" view)."""
    sizes = layer_sizes(in_features)
    layers: list[nn.Module] = []
    for width_in, width_out in zip(sizes[:-2], sizes[1:-1]):
        layers += [nn.Linear(width_in, width_out), nn.ReLU()]
    layers.append(nn.Linear(sizes[-2], sizes[-1]))
    return nn.Sequential(*layers)
