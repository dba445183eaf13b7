"""Checking, before the first episode, that every file a run will write can be written.

A run that would fail to write its results fails at once instead, on one line
naming the path: a leaderboard that is a folder or lies under a file, a folder
without write permission, a malformed leaderboard (`leaderboard.read_leaderboard`).
Nothing is created here; only permissions and kinds of existing paths are looked at.
"""

from __future__ import annotations

import os
from pathlib import Path

from blendbench.files import check_writable_file, check_writable_folder


def check_run_outputs(leaderboard: Path | None, store: Path | None, recording: Path | None, run_dir: Path | None) -> None:
    """Everything a `blendbench` run will write, checked before its first episode (None: not written).

    The leaderboard is also read, so a malformed one is refused now rather than after the episodes.
    """
    from blendbench.results.leaderboard import read_leaderboard

    if run_dir is not None:
        check_writable_folder(run_dir, "Hydra's run folder")
    if leaderboard is not None:
        check_writable_file(leaderboard, "leaderboard")
        read_leaderboard(os.path.realpath(leaderboard))
    if store is not None:
        check_writable_folder(store, "per-episode folder")
    if recording is not None:
        check_writable_file(recording, "logger.path")
