"""Tiny training budgets, the CSV reader and the process-tree readers (Linux /proc) shared by the training tests."""

import csv
from pathlib import Path

from blendbench.copilots.ddqn.settings import TrainSettings

# a few hundred env steps: 2 landers, updates from the 2nd batch on
TINY = dict(max_env_steps=300, num_envs=2, frames_per_batch=64, learning_starts=64, batch_size=32, progress=False)


def tiny_settings(**changes) -> TrainSettings:
    """conf/train.yaml's settings on the TINY budget, with `changes`."""
    return TrainSettings.defaults().replace(**{**TINY, **changes})


def csv_rows(path) -> list[dict[str, str]]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def children(pid) -> list[str]:
    """The ids of process `pid`'s children."""
    return (_read(f"/proc/{pid}/task/{pid}/children") or b"").decode().split()


def forked_children(pid) -> list[str]:
    """The children running `pid`'s own command line (forked from it, as the collector's worker is; not multiprocessing's helpers)."""
    command = _read(f"/proc/{pid}/cmdline")
    return [child for child in children(pid) if _read(f"/proc/{child}/cmdline") == command]


def running(pid) -> bool:
    status = _read(f"/proc/{pid}/status")
    return status is not None and b"State:\tZ" not in status  # a zombie has ended


def _read(path) -> bytes | None:
    try:
        return Path(path).read_bytes()
    except (FileNotFoundError, ProcessLookupError):
        return None
