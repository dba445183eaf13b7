"""`blendbench-calibrate`: fit a simulated pilot to people's solo rates and write its pilot YAML.

    blendbench-calibrate pilot=novice target=paper_bl1 out=conf/pilot/novice.yaml
    blendbench-calibrate pilot=novice target=path/to/study out=my_novice.yaml   (that study's own BL1 trials)

Settings (key=value): pilot (novice), target (paper_bl1, or a study folder),
episodes (calibration episodes a grid point, 500), seed (of the calibration
episodes, 7; keep it off the seed you check with), grid (full or tiny),
out (the YAML to write; default <pilot>.yaml here), throttle (0.75).
"""

from __future__ import annotations

import sys
from pathlib import Path

from blendbench.files import check_name_lengths, check_writable_file
from blendbench.errors import BlendbenchError, one_line_errors
from blendbench.settings import seed_number, whole_number

DEFAULTS = {"pilot": "novice", "target": "paper_bl1", "episodes": "500", "seed": "7", "grid": "full", "out": None, "throttle": "0.75"}
GRIDS = ("full", "tiny")


def parse(argv: list[str]) -> dict:
    """key=value words into the settings, every key known, numbers numbers, and `out` writable."""
    from blendbench.envs.lunar_lander import BlendLunarLander  # the throttle's range

    settings = dict(DEFAULTS)
    for word in argv:
        key, eq, value = word.partition("=")
        if not eq or key not in DEFAULTS:
            raise BlendbenchError(f"{word!r} is not a setting: give key=value with key one of {', '.join(DEFAULTS)}")
        settings[key] = value
    if settings["pilot"] != "novice":
        raise BlendbenchError(f"pilot={settings['pilot']} cannot be calibrated: only novice has a search grid")
    if settings["grid"] not in GRIDS:
        raise BlendbenchError(f"grid={settings['grid']} is not allowed: allowed are {', '.join(GRIDS)}")
    settings["episodes"] = whole_number("episodes", _read(settings["episodes"], int), 1)
    settings["seed"] = seed_number("seed", _read(settings["seed"], int))
    settings["throttle"] = BlendLunarLander.SETTINGS["throttle"].check("throttle", _read(settings["throttle"], float))
    settings["out"] = Path(settings["out"] or f"{settings['pilot']}.yaml")
    check_name_lengths(settings["out"], "out")  # before the grid search, not after it
    check_writable_file(settings["out"], "out")
    return settings


def _read(text: str, kind: type) -> int | float | str:
    """`text` as a `kind` (int, float), or as typed when it is none, for the check to refuse by name."""
    try:
        return kind(text)
    except ValueError:
        return text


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
    from blendbench.files import atomic_write
    from blendbench.pilots.calibration import NOVICE_GRID, TINY_GRID, grid_search

    settings = parse(argv)
    target, source = target_rates(settings["target"])
    grid = NOVICE_GRID if settings["grid"] == "full" else TINY_GRID

    def report(params, rates, d):
        print(" ".join(f"{k}={v}" for k, v in params.items()), "->", " ".join(f"{k}={v:.3f}" for k, v in rates.items()), f"d={d:.2f}", flush=True)

    fit = grid_search(settings["pilot"], grid, target, settings["episodes"], settings["seed"], settings["throttle"], report)
    out = settings["out"]
    command = "blendbench-calibrate " + " ".join(argv)
    text = yaml_text(settings, fit, target, source, command)
    atomic_write(out, lambda file: file.write(text), mode="w")
    print(f"wrote {out}: " + " ".join(f"{k}={v}" for k, v in fit.params.items()))
    return out


@one_line_errors("blendbench-calibrate")
def main(argv: list[str] | None = None) -> None:
    argv = sys.argv[1:] if argv is None else argv
    if {"-h", "--help"} & set(argv):
        print("usage: blendbench-calibrate [KEY=VALUE ...]\n\n" + __doc__.strip().replace("`", ""))
        return
    calibrate(argv)
