"""The DDQN agents' networks: fully connected ReLU layers, a linear output of 6 Q-values.

The paper's copilot is 32-64-32-16 (the default); Reddy et al.'s copilots and
pilot are 64-64 (baselines' `mlp([64, 64])`). Acting runs in numpy on the
weights (`numpy_layers`, `forward`): about 10 µs at batch 1 against about 60 µs
in torch (reference/perf-baselines.md, section 2).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from typing import TYPE_CHECKING

import numpy as np

from blendbench.actions import N_ACTIONS

if TYPE_CHECKING:  # torch only where a network is built (training): evaluation acts in numpy
    from torch import nn

HIDDEN = (32, 64, 32, 16)  # Singh & Heard 2023, Sec. III-B-1
MAX_WEIGHTS = 10_000_000  # the most weights and biases a network may have (the paper's has 5,078): 40 MB of float32

Layers = list[tuple[np.ndarray, np.ndarray]]  # (W transposed, b) per layer: x @ W + b is the torch Linear


def layer_sizes(in_features: int, hidden: Sequence[int] = HIDDEN) -> list[int]:
    """Every layer's width, input and output included: [in_features, *hidden, 6]."""
    return [in_features, *hidden, N_ACTIONS]


def weight_count(sizes: Sequence[int]) -> int:
    """How many weights and biases fully connected layers of widths `sizes` (inputs first, outputs last) have."""
    return sum((width_in + 1) * width_out for width_in, width_out in zip(sizes[:-1], sizes[1:]))


def layer_shapes(in_features: int, hidden: Sequence[int] = HIDDEN) -> dict[str, tuple[int, ...]]:
    """The state_dict shapes of `make_network(in_features, hidden)`, without building it: `<2i>.weight` (out, in) and
    `<2i>.bias` (out,) for Linear layer i (a ReLU between each two)."""
    sizes = layer_sizes(in_features, hidden)
    shapes = {}
    for layer, (width_in, width_out) in enumerate(zip(sizes[:-1], sizes[1:])):
        shapes[f"{2 * layer}.weight"], shapes[f"{2 * layer}.bias"] = (width_out, width_in), (width_out,)
    return shapes


def make_network(in_features: int, hidden: Sequence[int] = HIDDEN) -> nn.Sequential:
    """The Q-network for an observation of `in_features` values (7 for the "paper" view)."""
    from torch import nn

    sizes = layer_sizes(in_features, hidden)
    layers: list[nn.Module] = []
    for width_in, width_out in zip(sizes[:-2], sizes[1:-1]):
        layers += [nn.Linear(width_in, width_out), nn.ReLU()]
    layers.append(nn.Linear(sizes[-2], sizes[-1]))
    return nn.Sequential(*layers)


def numpy_layers(state_dict: Mapping, dtype=None) -> Layers:
    """The layers of a network's state_dict (torch tensors, or the numpy arrays a loaded checkpoint holds) as numpy arrays.

    With `dtype=None` they are views of the tensors (float32), so they follow the
    training's in-place updates; with a dtype they are copies. Evaluation uses
    float64, so that a row's Q-values do not depend on the batch it came in
    (float32 BLAS results do, in the last bits).
    """
    indices = sorted({int(key.split(".")[0]) for key in state_dict})
    layers = [(as_array(state_dict[f"{i}.weight"]).T, as_array(state_dict[f"{i}.bias"])) for i in indices]
    return layers if dtype is None else [(w.astype(dtype), b.astype(dtype)) for w, b in layers]


def as_array(weights) -> np.ndarray:
    """A tensor's numpy view (it follows the tensor's in-place updates), or a numpy array as it is."""
    return weights.detach().numpy() if hasattr(weights, "detach") else weights


def forward(layers: Layers, x: np.ndarray) -> np.ndarray:
    """The Q-values of observations `x`, shape (N, d) -> (N, 6) (or (d,) -> (6,))."""
    for weight, bias in layers[:-1]:
        x = x @ weight
        x += bias
        np.maximum(x, 0.0, out=x)  # in place: the same values as max(x @ W + b, 0), two arrays fewer a layer
    weight, bias = layers[-1]
    x = x @ weight
    x += bias
    return x
