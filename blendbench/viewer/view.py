"""`blendbench-view PATH...`: open recordings in the Rerun viewer that rerun-sdk ships.

Each path is checked first, so a missing or unreadable file gets one line
(`blendbench-view: error: ...`) and exit status 2 instead of an empty viewer.
`rerun PATH...` opens the same files without the check.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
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


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="blendbench-view", description="Open blendbench recordings in the Rerun viewer.")
    parser.add_argument("paths", nargs="+", type=Path, metavar="PATH", help="a .rrd file written by `blendbench logger=rerun`")
    args = parser.parse_args(argv)
    try:
        for path in args.paths:
            check_recording(path)
    except BlendbenchError as err:
        print(f"blendbench-view: error: {err}", file=sys.stderr)
        return 2
    return subprocess.call([viewer_executable(), *map(str, args.paths)])
