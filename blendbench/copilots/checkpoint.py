"""Copilot checkpoints: a `.pt` state_dict and, beside it, a `.json` saying how it was made.

Both files are written atomically (a temp file in the same folder, then
`os.replace`), so a reader never sees half a file. Loading checks everything a
copilot relies on and turns any problem into a one-line `BlendbenchError` that
names the file and what was expected.
"""

from __future__ import annotations

import contextlib
import json
import os
import tempfile
from pathlib import Path
from typing import IO, Callable

import torch

from blendbench.copilots.network import make_network
from blendbench.envs.observations import VIEW_SIZES, check_view
from blendbench.errors import BlendbenchError

StateDict = dict[str, torch.Tensor]


def metadata_path(path: str | os.PathLike) -> Path:
    """The metadata file of checkpoint `path`: the same name with `.json`."""
    return Path(path).with_suffix(".json")


def atomic_write(path: str | os.PathLike, write: Callable[[IO], None], mode: str = "wb") -> None:
    """Create or replace `path` with what `write(file)` writes, all or nothing."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.chmod(tmp, 0o644)  # mkstemp makes it private; a checkpoint is a shareable file
        with os.fdopen(fd, mode) as file:
            write(file)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def save_checkpoint(path: str | os.PathLike, state_dict: StateDict, metadata: dict) -> None:
    """Write the weights to `path` (.pt) and `metadata` to the .json beside it."""
    atomic_write(path, lambda f: torch.save(state_dict, f))
    atomic_write(metadata_path(path), lambda f: json.dump(metadata, f, indent=2), mode="w")


def load_checkpoint(path: str | os.PathLike, view: str) -> tuple[StateDict, dict]:
    """The weights and metadata at `path`, checked to be a copilot network for observation `view`."""
    path = Path(path)
    state_dict = _load_weights(path)
    _check_shapes(path, state_dict, check_view(view))
    return state_dict, _load_metadata(metadata_path(path))


def _load_weights(path: Path) -> StateDict:
    if not path.is_file():
        raise BlendbenchError(f"copilot checkpoint {path} not found: expected a .pt file written by blendbench-train")
    try:
        state_dict = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as err:  # any failure to unpickle means the file is not a checkpoint
        raise BlendbenchError(
            f"copilot checkpoint {path} is unreadable ({type(err).__name__}): expected a torch state_dict written by blendbench-train"
        ) from None
    if not isinstance(state_dict, dict) or not all(isinstance(v, torch.Tensor) for v in state_dict.values()):
        raise BlendbenchError(f"copilot checkpoint {path} holds a {type(state_dict).__name__}: expected a state_dict of tensors")
    return state_dict


def _check_shapes(path: Path, state_dict: StateDict, view: str) -> None:
    expected = {k: tuple(v.shape) for k, v in make_network(VIEW_SIZES[view]).state_dict().items()}
    found = {k: tuple(v.shape) for k, v in state_dict.items()}
    if found == expected:
        return
    first = found.get("0.weight")
    if first is not None and len(first) == 2 and first[1] != VIEW_SIZES[view]:
        raise BlendbenchError(
            f"copilot checkpoint {path} takes {first[1]} inputs: expected {VIEW_SIZES[view]} for the '{view}' observation view"
        )
    raise BlendbenchError(f"copilot checkpoint {path} is not a 32-64-32-16 network: expected layer shapes {expected}")


def _load_metadata(path: Path) -> dict:
    try:
        metadata = json.loads(path.read_text())
    except FileNotFoundError:
        raise BlendbenchError(f"copilot metadata {path} not found: every checkpoint needs its .json beside it") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise BlendbenchError(f"copilot metadata {path} is unreadable ({type(err).__name__}): expected JSON written by blendbench-train") from None
    if not isinstance(metadata, dict):
        raise BlendbenchError(f"copilot metadata {path} holds a {type(metadata).__name__}: expected a JSON object")
    return metadata
