"""Checkpoints of the DDQN agents: a `.pt` state_dict and, beside it, a `.json` saying how it was made.

Both files are written atomically (a temp file in the same folder, then
`os.replace`), so a reader never sees half a file, and the metadata is strict
JSON (no bare NaN). Loading checks everything a copilot relies on (finite
float32 weights, of the shapes and the observation view its metadata names)
and turns any problem into a one-line `BlendbenchError` that names the file and
what was expected.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

from blendbench.files import atomic_write
from blendbench.networks.network import HIDDEN, MAX_WEIGHTS, layer_shapes, weight_count
from blendbench.networks.pt_reader import read_state_dict
from blendbench.envs.observations import VIEW_SIZES, check_view
from blendbench.errors import BlendbenchError

StateDict = dict  # a network's weights by name: torch tensors while training, float32 numpy arrays once loaded (no torch)


def metadata_path(path: str | os.PathLike) -> Path:
    """The metadata file of checkpoint `path`: the same name with `.json`."""
    return Path(path).with_suffix(".json")


def save_checkpoint(path: str | os.PathLike, state_dict: StateDict, metadata: dict) -> None:
    """Write the weights to `path` (.pt) and `metadata` to the .json beside it."""
    import torch  # only the trainers write: evaluation reads without torch (pt_reader.py)

    atomic_write(path, lambda f: torch.save(state_dict, f))
    atomic_write(metadata_path(path), lambda f: json.dump(metadata, f, indent=2, allow_nan=False), mode="w")


def load_checkpoint(path: str | os.PathLike, view: str) -> tuple[StateDict, dict]:
    """The weights and metadata at `path`, checked to be a copilot network for observation `view` (its metadata's, if it names one)."""
    state_dict, metadata = load_network(path, VIEW_SIZES[check_view(view)], f"the '{view}' observation view")
    trained_on = metadata.get("observation", view)
    if trained_on != view:
        raise BlendbenchError(
            f"copilot checkpoint {path} was trained on the {trained_on!r} observation view (its metadata): "
            f"it cannot fly with the {view!r} view (copilot.observation)"
        )
    return state_dict, metadata


def load_network(
    path: str | os.PathLike,
    in_features: int,
    inputs: str,
    kind: str = "copilot",
    writer: str = "blendbench-train",
    hidden: tuple[int, ...] | None = None,
) -> tuple[StateDict, dict]:
    """The weights and metadata at `path`, checked to be a network of `in_features` inputs (`inputs` says which).

    The hidden layers are `hidden`, else the ones its metadata names (`layers`),
    else the paper's 32-64-32-16. `kind` (copilot, pilot, cloned pilot) names the
    file in errors, `writer` the command that writes such files.
    """
    path = Path(path)
    state_dict = load_weights(path, kind, writer)
    metadata = load_metadata(metadata_path(path), kind, writer)
    _check_shapes(path, state_dict, in_features, hidden or _hidden(metadata, metadata_path(path), kind), inputs, kind)
    return state_dict, metadata


def load_weights(path: Path, kind: str, writer: str) -> StateDict:
    """The state_dict at `path` as numpy arrays (read without torch), checked to hold finite float32 weights (what every
    trainer writes)."""
    try:
        found = path.is_file()
    except OSError as err:  # a name too long for the file system, say
        raise BlendbenchError(f"{kind} checkpoint {path} cannot be looked for ({err.strerror}): expected a .pt file written by {writer}") from None
    if not found:
        raise BlendbenchError(f"{kind} checkpoint {path} not found: expected a .pt file written by {writer}")
    try:
        state_dict = read_state_dict(path)
    except (OSError, ValueError) as err:  # any failure to unpickle means the file is not a checkpoint
        raise BlendbenchError(
            f"{kind} checkpoint {path} is unreadable ({type(err).__name__}): expected a torch state_dict written by {writer}"
        ) from None
    if not isinstance(state_dict, dict) or not all(isinstance(v, np.ndarray) for v in state_dict.values()):
        raise BlendbenchError(f"{kind} checkpoint {path} holds a {type(state_dict).__name__}: expected a state_dict of tensors")
    for key, tensor in state_dict.items():
        if tensor.dtype != np.float32:
            raise BlendbenchError(f"{kind} checkpoint {path} holds {key} as torch.{tensor.dtype}: expected float32 weights, as {writer} writes them")
        if not np.isfinite(tensor).all():
            raise BlendbenchError(f"{kind} checkpoint {path} holds non-finite weights (NaN or inf) in {key}: its training diverged; retrain it")
    return state_dict


def check_widths(path: Path, key: str, widths, kind: str, around: tuple[int, int] | None = None) -> None:
    """A one-line error unless metadata `key` (`widths`) is a list of positive layer widths of at most MAX_WEIGHTS weights.

    `around` is the (inputs, outputs) to count around them where `widths` are the hidden layers only.
    """
    if not (isinstance(widths, list) and widths and all(type(n) is int and n > 0 for n in widths)):
        raise BlendbenchError(f"{kind} metadata {path} has {key}={widths!r}: expected a list of positive layer widths")
    sizes = widths if around is None else [around[0], *widths, around[1]]
    if weight_count(sizes) > MAX_WEIGHTS:
        raise BlendbenchError(f"{kind} metadata {path} has {key}={widths}: more than the {MAX_WEIGHTS:,} weights a network may have")


def _hidden(metadata: dict, path: Path, kind: str) -> tuple[int, ...]:
    """The hidden layer widths the metadata's `layers` ([inputs, *hidden, 6]) names, checked; the paper's without it."""
    layers = metadata.get("layers")
    if layers is None:
        return HIDDEN
    check_widths(path, "layers", layers, kind)
    return tuple(layers[1:-1])


def _check_shapes(path: Path, state_dict: StateDict, in_features: int, hidden: tuple[int, ...], inputs: str, kind: str) -> None:
    expected = layer_shapes(in_features, hidden)  # shapes only: metadata naming huge layers allocates nothing
    found = {k: tuple(v.shape) for k, v in state_dict.items()}
    if found == expected:
        return
    first = found.get("0.weight")
    if first is not None and len(first) == 2 and first[1] != in_features:
        raise BlendbenchError(f"{kind} checkpoint {path} takes {first[1]} inputs: expected {in_features} for {inputs}")
    widths = "-".join(map(str, hidden))
    raise BlendbenchError(f"{kind} checkpoint {path} is not a {widths} network: expected layer shapes {expected}")


def load_metadata(path: Path, kind: str, writer: str) -> dict:
    try:
        metadata = json.loads(path.read_text())
    except FileNotFoundError:
        raise BlendbenchError(f"{kind} metadata {path} not found: every checkpoint needs its .json beside it") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise BlendbenchError(f"{kind} metadata {path} is unreadable ({type(err).__name__}): expected JSON written by {writer}") from None
    if not isinstance(metadata, dict):
        raise BlendbenchError(f"{kind} metadata {path} holds a {type(metadata).__name__}: expected a JSON object")
    return metadata
