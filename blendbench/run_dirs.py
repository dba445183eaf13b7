"""Where Hydra keeps each run's log and config: out of the working directory, in the user's state folder.

Hydra's default, `outputs/<date>/<time>/` (and `multirun/...` for sweeps) in the
folder the command runs in, leaves one folder per run beside the user's files.
blendbench's configs put them under `runs_root()` instead:

    $BLENDBENCH_RUNS_DIR                      if set
    $XDG_STATE_HOME/blendbench                else, if XDG_STATE_HOME is set
    ~/.local/state/blendbench                 else

as `runs/<date>/<time>/` (one run) and `multirun/<date>/<time>/<job>/` (a sweep),
each with Hydra's `<command>.log` and its `.hydra/` config files.
`hydra.run.dir=...` / `hydra.sweep.dir=...` on the command line still win.
"""

from __future__ import annotations

import os
from pathlib import Path

from omegaconf import OmegaConf

RESOLVER = "blendbench_runs"


def runs_root() -> Path:
    """The folder that holds every run's Hydra log (see the module's docstring)."""
    if os.environ.get("BLENDBENCH_RUNS_DIR"):
        return Path(os.environ["BLENDBENCH_RUNS_DIR"]).expanduser()
    state = os.environ.get("XDG_STATE_HOME") or Path.home() / ".local" / "state"
    return Path(state) / "blendbench"


def register_resolver() -> None:
    """Let configs name `runs_root()` as `${blendbench_runs:}`."""
    if not OmegaConf.has_resolver(RESOLVER):
        OmegaConf.register_new_resolver(RESOLVER, lambda: str(runs_root()))
