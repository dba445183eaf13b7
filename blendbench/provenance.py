"""Provenance: which code produced a result (evaluation's leaderboards, training's checkpoints, the study's recordings)."""

from __future__ import annotations

import functools
import subprocess
from pathlib import Path

import blendbench


@functools.cache
def git_commit(package: Path | None = None) -> str:
    """The commit of the blendbench checkout that produced a result ('unknown' outside git).

    '-dirty' when the code or configs differ from that commit: uncommitted changes
    under the package (`package`, default blendbench's own folder, assets included)
    or the top-level `conf/`. Results files (leaderboards/, written while a sweep
    runs) do not count.
    """
    here = package or Path(blendbench.__file__).resolve().parent
    try:
        out = subprocess.run(["git", "rev-parse", "--short=12", "HEAD"], cwd=here, capture_output=True, text=True, timeout=5)
        if out.returncode != 0:
            return "unknown"
        code = [".", str(here.parent / "conf")]
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--", *code], cwd=here, capture_output=True, text=True, timeout=5)
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return out.stdout.strip() + ("-dirty" if dirty.stdout.strip() else "")
