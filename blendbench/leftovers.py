"""What a killed run leaves behind (a recording's `.part`, an atomic write's `.tmp`), found and removed by the next.

A run that ends normally, fails or is stopped with Ctrl-C removes its own
partial files. One killed outright (SIGKILL, a lost node) cannot; the next run
removes them when they are certainly dead:

- a recording being written is `<file>.<host>-<pid>.part`: dead when that
  process no longer runs on this host;
- an atomic write's temp file, `.<file>.<random>.tmp`, lives for milliseconds:
  dead when it is older than `STALE_TMP_S` (a concurrent writer's fresh one is left alone).
"""

from __future__ import annotations

import contextlib
import os
import re
import socket
import time
from pathlib import Path

STALE_TMP_S = 600.0
PART_RE = re.compile(r"^(?P<name>.+)\.(?P<host>[^.]+)-(?P<pid>\d+)\.part$")


def part_path(path: Path) -> Path:
    """Where this process writes `path` before moving it into place."""
    return path.with_name(f"{path.name}.{_host()}-{os.getpid()}.part")


def remove_dead_parts(folder: Path, recursive: bool = False) -> list[Path]:
    """Remove the `.part` files under `folder` whose writer (on this host) no longer runs; the paths removed."""
    if not folder.is_dir():
        return []
    removed = []
    for part in folder.rglob("*.part") if recursive else folder.glob("*.part"):
        match = PART_RE.match(part.name)
        if match and match["host"] == _host() and not _alive(int(match["pid"])):
            with contextlib.suppress(FileNotFoundError):
                part.unlink()
                removed.append(part)
    return removed


def remove_stale_temps(path: Path) -> list[Path]:
    """Remove the atomic writes' temp files of `path` (`.<name>.*.tmp` beside it) older than `STALE_TMP_S`.

    The name may be a glob pattern: `store / "run-*.parquet"` stands for every run file of a per-episode folder.
    """
    if not path.parent.is_dir():
        return []
    removed = []
    for tmp in path.parent.glob(f".{path.name}.*.tmp"):
        with contextlib.suppress(FileNotFoundError):
            if time.time() - tmp.stat().st_mtime > STALE_TMP_S:
                tmp.unlink()
                removed.append(tmp)
    return removed


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _host() -> str:
    return socket.gethostname().split(".")[0].replace("-", "_") or "host"
