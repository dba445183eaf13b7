"""What every training run (DDQN, SAC) needs for its files: the checked output path, its command line, JSON means."""

from __future__ import annotations

import math
import os
import shlex
import sys
from pathlib import Path

from blendbench.errors import BlendbenchError


def checked_out(out) -> Path:
    """`out` as a path to a .pt file in a writable folder (made if missing), else a one-line error."""
    if not isinstance(out, str) or not out.endswith(".pt"):
        raise BlendbenchError(f"out={out!r} is not allowed: out must be a path ending in .pt")
    path = Path(out)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise BlendbenchError(f"out={out}: cannot create its folder ({err.strerror})") from None
    if not path.parent.is_dir() or not os.access(path.parent, os.W_OK):
        raise BlendbenchError(f"out={out}: its folder {path.parent} is not writable")
    return path


def this_command() -> str:
    """This process's command line, with the program's name only (`blendbench-train seed=0`)."""
    return shlex.join([Path(sys.argv[0]).name, *sys.argv[1:]])


def rounded(mean: float) -> float | None:
    """`mean` to 2 decimals for JSON; None (null) for nan, a mean of no episodes."""
    return None if math.isnan(mean) else round(mean, 2)
