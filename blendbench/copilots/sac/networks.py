"""The SAC copilot's networks, their checkpoint layout, and their numpy forms.

- **Actor**: the 7-value paper view (an expert's: the 9-value full view) -> ReLU hidden layers -> 4 values, split by
  `NormalParamExtractor` into a mean (loc, 2) and a scale (softplus, 2); the
  action is a `TanhNormal` sample, tanh(loc + scale * noise), in [-1, 1]^2. Its
  deterministic action (greedy evaluation, the shipped copilot) is tanh(loc).
- **Critic**: two Q heads, each the view and the action (9 values; an expert's 11) -> ReLU hidden
  layers -> 1 value. `SACLoss` keeps the two as one set of parameters stacked on
  a leading dimension (`qvalue_network_params`), plus their target copies.

A checkpoint (.pt) is a flat state_dict: `actor.<i>.weight`/`bias` for the
actor's Linear layers (i = 0, 2, 4, ...: the index in its `nn.Sequential`) and
`q<k>.<i>.weight`/`bias` for Q head k = 0, 1.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import torch
from tensordict.nn import NormalParamExtractor, TensorDictModule
from torch import nn
from torchrl.data import Bounded
from torchrl.modules import MLP, ProbabilisticActor, TanhNormal, ValueOperator
from torchrl.objectives import SACLoss

from blendbench.copilots.sac.lanes import ACTION_SIZE, OBSERVATION_SIZE
from blendbench.networks.network import as_array

Layers = list[tuple[np.ndarray, np.ndarray]]  # (W transposed, b) per Linear: x @ W + b
Q_HEADS = 2


def action_spec() -> Bounded:
    return Bounded(-1.0, 1.0, shape=(ACTION_SIZE,))


def make_actor(hidden: Sequence[int], in_features: int = OBSERVATION_SIZE) -> ProbabilisticActor:
    """The stochastic actor: `observation` (`in_features` values) -> `loc`, `scale` -> a TanhNormal `action` in [-1, 1]."""
    body = MLP(in_features=in_features, out_features=2 * ACTION_SIZE, num_cells=list(hidden), activation_class=nn.ReLU)
    module = TensorDictModule(nn.Sequential(body, NormalParamExtractor()), in_keys=["observation"], out_keys=["loc", "scale"])
    return ProbabilisticActor(
        module, in_keys=["loc", "scale"], spec=action_spec(), distribution_class=TanhNormal, distribution_kwargs={"low": -1.0, "high": 1.0}
    )


def make_qvalue(hidden: Sequence[int], in_features: int = OBSERVATION_SIZE) -> ValueOperator:
    """One Q head: (`observation`, `action`) -> `state_action_value` (torchrl's MLP concatenates its inputs)."""
    body = MLP(in_features=in_features + ACTION_SIZE, out_features=1, num_cells=list(hidden), activation_class=nn.ReLU)
    return ValueOperator(body, in_keys=["observation", "action"])


def checkpoint_state_dict(loss: SACLoss) -> dict[str, torch.Tensor]:
    """The actor's and both Q heads' current weights, as copies, in the checkpoint's flat layout."""
    state = {}
    for key, value in loss.actor_network_params.flatten_keys(".").items():
        state["actor." + _linear_key(key)] = value.detach().clone()
    for key, value in loss.qvalue_network_params.flatten_keys(".").items():
        for k in range(Q_HEADS):
            state[f"q{k}." + _linear_key(key)] = value[k].detach().clone()
    return dict(sorted(state.items()))


def _linear_key(key: str) -> str:
    """`module.0.module.0.2.weight` (torchrl's nesting) -> `2.weight`: the Linear's index in the MLP and the parameter."""
    index, parameter = key.split(".")[-2:]
    return f"{index}.{parameter}"


def expected_shapes(hidden: Sequence[int], in_features: int = OBSERVATION_SIZE) -> dict[str, tuple[int, ...]]:
    """The checkpoint's keys and shapes for hidden layers `hidden` and observations of `in_features` values."""
    shapes = {}
    for prefix, sizes in [("actor", [in_features, *hidden, 2 * ACTION_SIZE])] + [
        (f"q{k}", [in_features + ACTION_SIZE, *hidden, 1]) for k in range(Q_HEADS)
    ]:
        for layer, (width_in, width_out) in enumerate(zip(sizes[:-1], sizes[1:])):
            shapes[f"{prefix}.{2 * layer}.weight"] = (width_out, width_in)
            shapes[f"{prefix}.{2 * layer}.bias"] = (width_out,)
    return dict(sorted(shapes.items()))


def numpy_layers(state_dict: Mapping, prefix: str, dtype=np.float64) -> Layers:
    """The Linear layers under `prefix` (`actor`, `q0`, `q1`) as numpy (W transposed, b) copies of `dtype`."""
    indices = sorted({int(key.split(".")[1]) for key in state_dict if key.startswith(prefix + ".")})
    return [
        (as_array(state_dict[f"{prefix}.{i}.weight"]).T.astype(dtype), as_array(state_dict[f"{prefix}.{i}.bias"]).astype(dtype))
        for i in indices
    ]


def mlp(layers: Layers, x: np.ndarray) -> np.ndarray:
    """ReLU hidden layers, linear output: (N, d) -> (N, out)."""
    for weight, bias in layers[:-1]:
        x = x @ weight
        x += bias
        np.maximum(x, 0.0, out=x)
    weight, bias = layers[-1]
    return x @ weight + bias


def deterministic_actions(actor: Layers, obs: np.ndarray) -> np.ndarray:
    """The actor's deterministic actions tanh(loc), (N, 7) (an expert's (N, 9)) -> (N, 2): `NormalParamExtractor` puts loc first."""
    return np.tanh(mlp(actor, obs)[:, :ACTION_SIZE])
