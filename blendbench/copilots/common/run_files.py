"""What every training run (DDQN, SAC) shares: its checked output path (the user's, or with `ship` the package's
assets), its command line, the divergence check and the exit status of an interrupted run (its metadata:
`metadata.py`; the lines it ends with: `summary.py`)."""

from __future__ import annotations

import logging
import shlex
import signal
import sys
from collections.abc import Iterable
from pathlib import Path

import torch

from blendbench.copilots.common.checkpoints import ASSETS
from blendbench.files import check_name_lengths, check_writable_file
from blendbench.errors import BlendbenchError

RUN_SUFFIXES = (".pt", ".json", ".csv")  # every run's files: the checkpoint, its metadata and its training log


def run_out(out, ship) -> str:
    """The checkpoint a run writes: `out`, or with `ship` out's file name in the installed package's assets folder.

    Replacing a shipped checkpoint is only done on purpose: an `out` inside the
    package's assets without `ship=true` is a one-line error, and so is one in a
    `blendbench/` folder of the working directory, which `import blendbench` would
    find there instead of the package (an empty namespace package).
    """
    if not isinstance(ship, bool):
        raise BlendbenchError(f"ship={ship!r} is not allowed: ship must be true or false")
    if not isinstance(out, str):
        return out  # checked_out says what is wrong with it
    if ship:
        return str(ASSETS / Path(out).name)
    if Path(out).resolve().is_relative_to(ASSETS.resolve()):
        raise BlendbenchError(
            f"out={out} is inside the installed package's assets ({ASSETS}): ship=true replaces a shipped checkpoint "
            "(docs/copilot.md, \"Retraining\"); otherwise leave out= at its default (copilots/) or name another folder"
        )
    if not Path(out).is_absolute() and Path(out).parts[0] == "blendbench":
        raise BlendbenchError(
            f"out={out} would make a blendbench/ folder here, which `import blendbench` would then find instead of the package: "
            "name another folder (the default: copilots/), or ship=true to replace a shipped checkpoint"
        )
    return out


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


def follow_progress(progress: bool) -> None:
    """Let torchrl's own log lines (its logger's INFO, as `Initialized LazyTensorStorage ...`) show only with `progress`."""
    logging.getLogger("torchrl").setLevel(logging.INFO if progress else logging.WARNING)


def close_bar(bar, stopped: str | None) -> None:
    """Close the progress bar (of env steps, toward `max_env_steps`) at 100% when the run ended on its own (the criterion,
    a cap), so its last line says the run is over; an interrupted run's stays where it stopped."""
    if stopped not in (None, "interrupted"):
        bar.total = bar.n
        bar.refresh()
    bar.close()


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

