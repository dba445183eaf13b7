"""Checking, before the first episode, that every file a run will write can be written.

A run that would fail to write its results fails at once instead, on one line
naming the path: a leaderboard that is a folder or lies under a file, a folder
without write permission, a malformed leaderboard (`leaderboard.read_leaderboard`).
Nothing is created here; only permissions and kinds of existing paths are looked at.
"""

from __future__ import annotations

import os
from pathlib import Path

from blendbench.errors import BlendbenchError


def _nearest_existing(path: Path) -> Path:
    while not path.exists() and path != path.parent:
        path = path.parent
    return path


def _check_creatable(path: Path, what: str) -> None:
    """`path` does not exist yet: its nearest existing ancestor must be a folder we may write in."""
    ancestor = _nearest_existing(path.parent)
    if not ancestor.is_dir():
        raise BlendbenchError(f"{what} {path} cannot be written: {ancestor} is a file, not a folder")
    if not os.access(ancestor, os.W_OK | os.X_OK):
        raise BlendbenchError(f"{what} {path} cannot be written: no write permission in {ancestor}")


def check_writable_file(path: str | os.PathLike, what: str) -> None:
    """Refuse, on one line, a file path (`what` names it: 'leaderboard', ...) that cannot be created or replaced."""
    path = Path(os.path.realpath(path))
    if path.is_dir():
        raise BlendbenchError(f"{what} {path} cannot be written: it is a folder, expected a file path")
    if path.exists():
        if not os.access(path.parent, os.W_OK | os.X_OK):
            raise BlendbenchError(f"{what} {path} cannot be replaced: no write permission in {path.parent}")
        return
    _check_creatable(path, what)


def check_writable_folder(path: str | os.PathLike, what: str) -> None:
    """Refuse, on one line, a folder path (`what` names it) that cannot be created or written in."""
    path = Path(os.path.realpath(path))
    if path.exists():
        if not path.is_dir():
            raise BlendbenchError(f"{what} {path} cannot be written: it is a file, expected a folder")
        if not os.access(path, os.W_OK | os.X_OK):
            raise BlendbenchError(f"{what} {path} cannot be written: no write permission")
        return
    _check_creatable(path, what)


def check_run_outputs(leaderboard: Path | None, store: Path | None, recording: Path | None, run_dir: Path | None) -> None:
    """Everything a `blendbench` run will write, checked before its first episode (None: not written).

    The leaderboard is also read, so a malformed one is refused now rather than after the episodes.
    """
    from blendbench.evaluation.leaderboard import read_leaderboard

    if run_dir is not None:
        check_writable_folder(run_dir, "Hydra's run folder")
    if leaderboard is not None:
        check_writable_file(leaderboard, "leaderboard")
        read_leaderboard(os.path.realpath(leaderboard))
    if store is not None:
        check_writable_folder(store, "per-episode folder")
    if recording is not None:
        check_writable_file(recording, "logger.path")
