"""`blendbench-view PATH...`: open recordings in the Rerun viewer that rerun-sdk ships.

Each path is checked first, so a missing or unreadable file gets one line
(`blendbench-view: error: ...`) and exit status 2 instead of an empty viewer.
`rerun PATH...` opens the same files without the check.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

from blendbench.errors import BlendbenchError
from blendbench.viewer.files import check_recording, viewer_executable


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
