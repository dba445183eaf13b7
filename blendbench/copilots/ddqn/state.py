"""Resuming training: the state file beside a checkpoint, `<name>.state.pt`.

`blendbench-train ... resume=<checkpoint>.pt` continues the run that wrote it.

Restored: the online and target network weights, Adam's state, the training log
(episodes, returns, env steps, wall time), hence the running 100-episode mean
and ε (a function of the episodes or env steps), and the best weights so far.
Not restored: the replay buffer (it refills; updates wait for `learning_starts`
transitions again), the episodes in flight (the landers start new ones, reset
with `seed + env_steps + i`), the random streams (new ones from the seed and the
env steps) and the target-copy phase (the next copy comes
`target_update_interval` updates after the restart). So a resumed run is a
faithful continuation, not a bit-identical one.
"""

from __future__ import annotations

from pathlib import Path

import torch
from torch import nn

from blendbench.files import atomic_write
from blendbench.copilots.common.training_log import TrainingLog
from blendbench.errors import BlendbenchError


STATE_SUFFIX = ".state.pt"  # x.pt's training state is x.state.pt
# torchrl DQNLoss's state keys (states written before loss.py) -> DoubleDQNLoss's
DQNLOSS_PREFIXES = {"value_network_params.module.0.module.": "network.", "target_value_network_params.module.0.module.": "target_network."}


def state_path(checkpoint: str | Path) -> Path:
    """The state file of a checkpoint: `x.pt` -> `x.state.pt`."""
    return Path(checkpoint).with_suffix(STATE_SUFFIX)


def save_state(
    checkpoint: Path, layers: list[int], loss: nn.Module, optimizer, log: TrainingLog, best: tuple | None, commands: list[str]
) -> None:
    """Write everything `load_state` gives back, atomically; `commands`: every command of the run so far."""
    state = {
        "layers": layers,
        "commands": commands,
        "loss": loss.state_dict(),  # DoubleDQNLoss's online and target networks (loss.py)
        "optimizer": optimizer.state_dict(),
        "log": log.state(),
        "best": None if best is None else {"state_dict": best[0], "episode": best[1]},
    }
    atomic_write(state_path(checkpoint), lambda f: torch.save(state, f))


def load_state(checkpoint: str | Path, layers: list[int]) -> dict:
    """The state saved beside `checkpoint`, checked to be for a network of `layers`; else a one-line error."""
    path = state_path(checkpoint)
    if not path.is_file():
        raise BlendbenchError(f"resume={checkpoint}: its training state {path} is not there (blendbench-train writes it beside the checkpoint)")
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as err:  # any failure to unpickle means the file is not a training state
        raise BlendbenchError(f"resume={checkpoint}: its training state {path} is unreadable ({type(err).__name__})") from None
    if not isinstance(state, dict) or state.get("layers") != layers:
        found = state.get("layers") if isinstance(state, dict) else None
        raise BlendbenchError(
            f"resume={checkpoint} trained a network with layers {found}: this run's are {layers} (same agent and observation needed)"
        )
    return state


def restore(state: dict, loss: nn.Module, optimizer) -> tuple[TrainingLog, tuple | None]:
    """Load the weights and Adam's state; return the continued log and the best weights so far."""
    loss.load_state_dict(_from_dqnloss(state["loss"]))
    optimizer.load_state_dict(state["optimizer"])
    best = state["best"]
    return TrainingLog(state["log"]), None if best is None else (best["state_dict"], best["episode"])


def _from_dqnloss(state_dict: dict) -> dict:
    """A loss state in DoubleDQNLoss's keys: a state written before it (torchrl DQNLoss's keys) is renamed."""
    if "_value_estimator.gamma" not in state_dict:
        return state_dict
    renamed = {"gamma": state_dict["_value_estimator.gamma"]}
    for key, value in state_dict.items():
        for old, new in DQNLOSS_PREFIXES.items():
            if key.startswith(old):
                renamed[new + key[len(old):]] = value
    return renamed
