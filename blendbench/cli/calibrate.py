"""`blendbench-calibrate`: fit a simulated pilot to people's solo rates and write its pilot YAML.

    blendbench-calibrate pilot=novice target=paper_bl1 out=conf/pilot/novice.yaml
    blendbench-calibrate pilot=novice target=path/to/study out=my_novice.yaml   (that study's own BL1 trials)

A Hydra command like the others: its settings and defaults are conf/calibrate.yaml's, `--help` lists them
(help.py), and every mistake is refused in one line before the grid search (preflight.py), Hydra's log of the
run going to the user's state folder (run_dirs.py).
"""

from __future__ import annotations

import sys
from collections.abc import Mapping
from pathlib import Path

import hydra
from omegaconf import DictConfig

from blendbench.cli.run_dirs import leave_no_folder_when_refused, register_resolver
from blendbench.files import check_name_lengths, check_writable_file
from blendbench.errors import BlendbenchError, one_line_errors
from blendbench.settings import seed_number, whole_number

PROG = "blendbench-calibrate"
GRIDS = ("full", "tiny")
register_resolver()  # `${blendbench_runs:}` in conf/calibrate.yaml's hydra.run.dir


def checked_settings(cfg: Mapping) -> dict:
    """conf/calibrate.yaml's settings as composed (`pilot`: the pilot config's name), checked: a pilot with a grid, a known grid, numbers in range, `out` writable."""
    from blendbench.envs.lunar_lander import BlendLunarLander  # the throttle's range

    settings = {key: cfg[key] for key in ("target", "episodes", "seed", "grid", "out", "throttle")}
    settings["pilot"] = cfg.pilot.name
    if settings["pilot"] != "novice":
        raise BlendbenchError(f"pilot={settings['pilot']} cannot be calibrated: only novice has a search grid")
    if settings["grid"] not in GRIDS:
        raise BlendbenchError(f"grid={settings['grid']} is not allowed: allowed are {', '.join(GRIDS)}")
    settings["target"] = str(settings["target"])
    settings["episodes"] = whole_number("episodes", settings["episodes"], 1)
    settings["seed"] = seed_number("seed", settings["seed"])
    settings["throttle"] = BlendLunarLander.SETTINGS["throttle"].check("throttle", settings["throttle"])
    settings["out"] = Path(str(settings["out"] or f"{settings['pilot']}.yaml"))
    check_name_lengths(settings["out"], "out")  # before the grid search, not after it
    check_writable_file(settings["out"], "out")
    return settings


def check_calibrate(cfg: DictConfig) -> None:
    """The composed config checked, for preflight (before Hydra makes a folder) and again in the job."""
    checked_settings(cfg)
    target_rates(str(cfg.target))


def target_rates(target: str) -> tuple[dict, str]:
    """The rates to fit and where they come from: the paper's BL1, or a study folder's BL1 trials (last 30 episodes)."""
    from blendbench.pilots.calibration import PAPER_BL1

    if target == "paper_bl1":
        return dict(PAPER_BL1), "the paper's Table I, BL1 (six people alone, the last 30 of 100 episodes)"
    folder = Path(target)
    if not _is_folder(folder):
        raise BlendbenchError(f"target={target} is neither paper_bl1 nor a study folder")
    from blendbench.study.analysis import BASELINE, per_participant
    from blendbench.study.study_data import load_study

    values = per_participant(load_study(folder, {}), last_n=30)
    bl1 = values[values.condition == BASELINE]
    if bl1.empty:
        raise BlendbenchError(f"study folder {folder} has no {BASELINE} trial to calibrate to")
    rates = {k: float(bl1[k].mean()) for k in ("crash_rate", "success_rate", "pad_rate", "reward")}
    return rates, f"{len(bl1)} participants' {BASELINE} trials in {folder} (the last 30 episodes each)"


def _is_folder(path: Path) -> bool:
    """Whether `path` is a folder (a name too long for the file system is none)."""
    try:
        return path.is_dir()
    except OSError:
        return False


def yaml_text(settings: dict, fit, target: dict, source: str, command: str) -> str:
    """The pilot YAML: the fitted parameters, with how they were made and what they gave."""
    from blendbench.pilots.calibration import BAND, within_band

    lines = [
        f"# A novice pilot, fitted by: {command}",
        f"# Target: {source}: " + ", ".join(f"{k} {v:.4g}" for k, v in target.items()),
        f"# Fit ({fit.points} grid points, {settings['episodes']} calibration episodes each, seed {settings['seed']}, throttle {settings['throttle']:g}): "
        + ", ".join(f"{k} {v:.4g}" for k, v in fit.rates.items()) + f"; distance {fit.distance:.3g}; "
        + ("every rate within" if within_band(fit.rates, target) else "NOT every rate within") + f" {BAND} of its target",
        "# The model and why: blendbench/pilots/novice.py; the search: blendbench/pilots/calibration.py.",
        f"name: {settings['pilot']}",
    ]
    return "\n".join(lines + [f"{k}: {v}" for k, v in fit.params.items()]) + "\n"


def calibrate(argv: list[str]) -> Path:
    """Fit as the command line `argv` (KEY=VALUE words) says, composed and checked as `blendbench-calibrate` does it."""
    from blendbench.cli.preflight import preflight

    [cfg] = preflight("calibrate", argv, check_calibrate)
    return fit_and_write(checked_settings(cfg), f"{PROG} " + " ".join(argv))


def fit_and_write(settings: dict, command: str) -> Path:
    """Search the pilot's grid for the target's rates, printing each point, and write the fitted pilot's YAML."""
    from blendbench.files import atomic_write
    from blendbench.pilots.calibration import NOVICE_GRID, TINY_GRID, grid_search

    target, source = target_rates(settings["target"])
    grid = NOVICE_GRID if settings["grid"] == "full" else TINY_GRID

    def report(params, rates, d):
        print(" ".join(f"{k}={v}" for k, v in params.items()), "->", " ".join(f"{k}={v:.3f}" for k, v in rates.items()), f"d={d:.2f}", flush=True)

    fit = grid_search(settings["pilot"], grid, target, settings["episodes"], settings["seed"], settings["throttle"], report)
    out = settings["out"]
    text = yaml_text(settings, fit, target, source, command)
    atomic_write(out, lambda file: file.write(text), mode="w")
    print(f"wrote {out}: " + " ".join(f"{k}={v}" for k, v in fit.params.items()))
    return out


@hydra.main(config_path="pkg://blendbench.conf", config_name="calibrate", version_base="1.3")
@one_line_errors(PROG)
@leave_no_folder_when_refused
def _calibrate(cfg: DictConfig) -> None:
    check_calibrate(cfg)  # again in the job: preflight leaves some command lines to Hydra
    fit_and_write(checked_settings(cfg), f"{PROG} " + " ".join(sys.argv[1:]))


@one_line_errors(PROG)
def main() -> None:
    """`blendbench-calibrate`: `--help`, or the command line composed and checked, then fitted by Hydra's job."""
    from blendbench.cli.help import print_help_if_asked
    from blendbench.cli.preflight import preflight

    print_help_if_asked(PROG, sys.argv[1:])
    preflight("calibrate", sys.argv[1:], check_calibrate)
    _calibrate()
