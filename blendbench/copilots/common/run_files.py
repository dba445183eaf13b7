"""What every training run (DDQN, SAC) shares: its checked output path, its command line, the divergence check
and the exit status of an interrupted run (its metadata: `metadata.py`)."""

from __future__ import annotations

import shlex
import signal
import sys
from collections.abc import Iterable
from pathlib import Path

import torch

from blendbench.files import check_name_lengths, check_writable_file
from blendbench.errors import BlendbenchError

RUN_SUFFIXES = (".pt", ".json", ".csv")  # every run's files: the checkpoint, its metadata and its training log


def checked_out(out, *more_suffixes: str) -> Path:
    """`out` as the path of a .pt checkpoint whose run files can all be written, else a one-line error.

    Checked before any training, so that a bad `out` loses none: each of the
    run's files (`RUN_SUFFIXES` and `more_suffixes` beside the .pt) must have a
    name the file system holds (its temp file's too), must not be a folder, and
    must lie in a folder this process may write in or create. Nothing is made here.
    """
    if not isinstance(out, str) or not out.endswith(".pt"):
        raise BlendbenchError(f"out={out!r} is not allowed: out must be a path ending in .pt")
    path = Path(out)
    for file in (path.with_suffix(suffix) for suffix in (*RUN_SUFFIXES, *more_suffixes)):
        check_name_lengths(file, f"out={out}: its file")
        check_writable_file(file, f"out={out}: its file")
    return path


def check_finite(loss: torch.Tensor, parameters: Iterable[torch.Tensor], env_steps: int) -> None:
    """A one-line error, so that no checkpoint is written, once training has diverged: its `loss` or a weight is NaN or inf."""
    if not (torch.isfinite(loss).all() and all(torch.isfinite(p).all() for p in parameters)):
        raise BlendbenchError(
            f"training diverged by env step {env_steps}: its loss or weights are no longer finite (NaN or inf), "
            "so no checkpoint was written; try a smaller lr"
        )


def exit_if_interrupted(stopped: str, signum: int | None, out: Path, resumable: bool) -> None:
    """If a signal stopped the run, say where its files are, on one line, and exit with 128 + its number (130 Ctrl-C, 143 SIGTERM)."""
    if stopped != "interrupted":
        return
    for later in (signal.SIGINT, signal.SIGTERM):  # the run is over: a signal still coming must not cut its exit short
        signal.signal(later, signal.SIG_IGN)
    signum = signum or signal.SIGINT
    name = "Ctrl-C" if signum == signal.SIGINT else signal.Signals(signum).name
    resume = f"; resume={out} continues it" if resumable else ""
    print(f"blendbench: interrupted ({name}): the run so far is written to {out} and the files beside it{resume}", file=sys.stderr)
    sys.exit(128 + signum)


def this_command() -> str:
    """This process's command line, with the program's name only (`blendbench-train seed=0`)."""
    return shlex.join([Path(sys.argv[0]).name, *sys.argv[1:]])

