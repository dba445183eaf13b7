"""Printing a block of lines in one piece, so parallel jobs (Hydra's joblib launcher) never interleave them."""

from __future__ import annotations

import contextlib
import fcntl
import os
import sys


def print_whole(text: str) -> None:
    """Write `text` and a newline to stdout in one `write` call, holding a lock on stdout while it goes out.

    Jobs of a joblib sweep share the parent's stdout; a table printed line by
    line would interleave with another job's. One write of the whole block (under
    an advisory lock where stdout allows one) keeps each job's table together.
    """
    sys.stdout.flush()
    data = (text.rstrip("\n") + "\n").encode(sys.stdout.encoding or "utf-8", errors="replace")
    fd = sys.stdout.fileno()
    with _locked(fd):
        view = memoryview(data)
        while view:
            view = view[os.write(fd, view):]


@contextlib.contextmanager
def _locked(fd: int):
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
    except OSError:  # a stream that takes no lock: the single write is all there is
        yield
        return
    try:
        yield
    finally:
        fcntl.flock(fd, fcntl.LOCK_UN)
