"""Where a result came from: the code's commit and the content hash of a checkpoint."""

from __future__ import annotations

import functools
import hashlib
import os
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


@functools.cache
def _sha256(path: str, size: int, mtime_ns: int) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def file_sha256(path: str | os.PathLike, digits: int = 12) -> str:
    """The first `digits` hex digits of the SHA-256 of the file's bytes (a retrained checkpoint gets a new one)."""
    stat = os.stat(path)
    return _sha256(str(Path(path).resolve()), stat.st_size, stat.st_mtime_ns)[:digits]
