"""The viewer program rerun-sdk ships, and a recording checked readable before it is opened."""

from __future__ import annotations

import os
import shutil
import sys
import warnings
from pathlib import Path

from blendbench.errors import BlendbenchError


def viewer_executable() -> str:
    """The `rerun` command (the viewer), on PATH or beside this Python, as in an unactivated virtual env."""
    return shutil.which("rerun") or shutil.which("rerun", path=os.path.dirname(sys.executable)) or "rerun"


def check_recording(path: Path) -> None:
    """Raise a BlendbenchError unless `path` is a Rerun recording this rerun-sdk can read."""
    from rerun.chunk import RrdReader

    if not path.is_file():
        raise BlendbenchError(f"recording '{path}' does not exist: give the .rrd file that `blendbench logger=rerun` wrote")
    try:
        with warnings.catch_warnings():  # a damaged file also warns; the error below says it once
            warnings.simplefilter("ignore")
            recordings = RrdReader(path).recordings()
    except (OSError, RuntimeError, ValueError) as err:
        reason = str(err).splitlines()[0] if str(err) else type(err).__name__
        raise BlendbenchError(f"'{path}' is not a readable Rerun recording ({reason})") from None
    if not recordings:
        raise BlendbenchError(f"'{path}' holds no recording, only viewer layouts")
