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

A run refused inside its job (`leave_no_folder_when_refused`) takes back the
folder Hydra made for it, when nothing but Hydra's own files lie in it, and the
folders above it that it made (up to the nearest that existed before it began).
"""

from __future__ import annotations

import contextlib
import functools
import os
import shutil
from pathlib import Path

from omegaconf import OmegaConf

from blendbench.errors import BlendbenchError

RESOLVER = "blendbench_runs"
SWEEP_FILE = "multirun.yaml"  # what Hydra writes in a sweep's folder, beside its jobs' folders
_existed: set[Path] = set()  # for each run folder the preflight looked at, the nearest folder above it that existed then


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


def note_existing_above(run_folder: str | os.PathLike) -> None:
    """Remember the nearest folder at or above `run_folder` that exists now, before Hydra makes any."""
    folder = Path(os.path.abspath(run_folder))
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    _existed.add(folder)


def leave_no_folder_when_refused(job):
    """Decorate a Hydra job: when it is refused (a BlendbenchError), Hydra's folder for it is removed (module docstring)."""

    @functools.wraps(job)
    def wrapped(cfg):
        try:
            return job(cfg)
        except BlendbenchError:
            _remove_job_folder()
            raise

    return wrapped


def _remove_job_folder() -> None:
    from hydra.core.hydra_config import HydraConfig

    hydra = HydraConfig.get()
    remove_run_folder(Path(hydra.runtime.output_dir), {hydra.output_subdir, f"{hydra.job.name}.log"})


def remove_run_folder(folder: Path, hydras: set[str]) -> None:
    """Remove `folder` if it holds only the names `hydras` (Hydra's files), and the folders above it that this command made."""
    made_below = [above for above in _existed if above in folder.parents]  # none in a joblib worker: it did not preflight
    if not made_below or not folder.is_dir() or any(p.name not in hydras for p in folder.iterdir()):
        return
    shutil.rmtree(folder)
    boundary, above = max(made_below, key=lambda p: len(p.parts)), folder.parent
    while above != boundary and _remove_if_empty(above):
        above = above.parent


def _remove_if_empty(folder: Path) -> bool:
    """Remove `folder` if it holds nothing (or only a sweep's multirun.yaml, its jobs gone); whether it did."""
    names = [p.name for p in folder.iterdir()]
    if names not in ([], [SWEEP_FILE]):
        return False
    with contextlib.suppress(FileNotFoundError):
        (folder / SWEEP_FILE).unlink()
    try:
        folder.rmdir()
    except OSError:  # a folder another run just made in it
        return False
    return True
