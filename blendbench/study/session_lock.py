"""One session at a time per participant: a lock in the participant's folder, held while a session runs.

Two sessions of one participant would fly the same trials and replace each
other's recordings and state. A session takes `<participant>/.session.lock`
(`filelock`: an OS lock, which ends with the process, also on a crash or a
kill -9) without waiting, so a second session is refused in one line before it
makes or flies anything. `blendbench-study run` takes it before Hydra makes the
session's folder and holds it until the process ends; `run_session` takes it
again (the same lock: re-entrant in one process) for library callers.
"""

from __future__ import annotations

import contextlib
from pathlib import Path

import filelock

from blendbench.errors import BlendbenchError

LOCK_FILE = ".session.lock"


def hold(folder: Path, participant: str) -> filelock.FileLock:
    """Take `participant`'s lock in `folder` (made if missing) at once, or refuse: another session has it."""
    path = folder / LOCK_FILE
    try:
        folder.mkdir(parents=True, exist_ok=True)
        lock = filelock.FileLock(path.resolve(), timeout=0, is_singleton=True)
        lock.acquire()
    except filelock.Timeout:
        raise BlendbenchError(
            f"participant {participant} has a session running (another blendbench-study run holds {path}): "
            "let it finish or stop it, then run again; it resumes where that one stopped"
        ) from None
    except OSError as err:
        raise BlendbenchError(f"cannot make {participant}'s lock file {path} ({err.strerror or type(err).__name__})") from None
    return lock


@contextlib.contextmanager
def held(folder: Path, participant: str):
    """`participant`'s lock for the duration of the block (still held after it if it was before)."""
    lock = hold(folder, participant)
    try:
        yield
    finally:
        lock.release()
