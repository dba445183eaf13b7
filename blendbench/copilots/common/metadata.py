"""The one writer of a training run's files: its log (.csv), then its checkpoint (.pt) and, last, its metadata (.json).

The metadata is the algorithm's own fields, then what every run records the
same way: the library versions, the settings, the log's file name and the time.
"""

from __future__ import annotations

import math
from datetime import datetime, timezone
from pathlib import Path

import gymnasium
import torch
import torchrl

import blendbench
from blendbench.copilots.common.training_log import TrainingLog
from blendbench.networks.checkpoint import save_checkpoint


def write_run_files(out: Path, state_dict: dict, log: TrainingLog, fields: dict, settings: dict) -> None:
    """Write `log` beside `out`, then `state_dict` at `out` with its metadata: `fields`, the versions, `settings`, the log, the time."""
    log_path = out.with_suffix(".csv")
    log.write_csv(log_path)
    metadata = {
        **fields,
        "versions": {
            "torch": torch.__version__,
            "torchrl": torchrl.__version__,
            "gymnasium": gymnasium.__version__,
            "blendbench": blendbench.__version__,
        },
        "settings": settings,
        "log": log_path.name,
        "created": datetime.now(timezone.utc).isoformat(timespec="seconds"),
    }
    save_checkpoint(out, state_dict, metadata)


def rounded(mean: float) -> float | None:
    """`mean` to 2 decimals for JSON; None (null) for nan, a mean of no episodes."""
    return None if math.isnan(mean) else round(mean, 2)
