"""Sweep speed-up from Hydra's joblib launcher on this machine.

    python benchmarks/sweep_speed.py [--reps 3] [--episodes 100] [--jobs 2]

Times one 8-condition sweep (`+arbitrator=abeta beta=0.1,...,0.8`, laggy pilot,
shipped copilot) run by Hydra's basic launcher (one job after another) and by the
joblib launcher (`--jobs` worker processes), alternating, `--reps` times each.
Reports the medians and their ratio (goal: >= 1.7x on 2 cores), checks both
sweeps wrote the same 8 rows, writes benchmarks/results/sweep_speed.json and
prints the speed-up on its last line.
"""

import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

RESULTS = Path(__file__).parent / "results" / "sweep_speed.json"
BETAS = ",".join(f"{b / 10:.1f}" for b in range(1, 9))


def sweep(launcher: list[str], episodes: int, workdir: Path) -> tuple[float, list[dict]]:
    board = workdir / "board.csv"
    board.unlink(missing_ok=True)
    command = [str(Path(sys.executable).with_name("blendbench")), "-m", *launcher, "+arbitrator=abeta", f"beta={BETAS}",
               f"episodes={episodes}", f"leaderboard.path={board}", "progress=false", f"hydra.sweep.dir={workdir / 'multirun'}"]
    start = time.perf_counter()
    subprocess.run(command, check=True, capture_output=True, cwd=workdir)
    elapsed = time.perf_counter() - start
    with board.open() as f:
        rows = sorted(csv.DictReader(f), key=lambda r: r["beta"])
    return elapsed, rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reps", type=int, default=3)
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    times = {"basic": [], "joblib": []}
    with tempfile.TemporaryDirectory() as tmp:
        workdir = Path(tmp)
        for rep in range(args.reps):
            basic, basic_rows = sweep([], args.episodes, workdir)
            joblib, joblib_rows = sweep(["hydra/launcher=joblib", f"hydra.launcher.n_jobs={args.jobs}"], args.episodes, workdir)
            metric = lambda rows: [(r["beta"], r["reward_mean"], r["pad_rate"]) for r in rows]  # noqa: E731
            assert len(basic_rows) == 8 and metric(basic_rows) == metric(joblib_rows), "the two launchers disagree"
            times["basic"].append(basic)
            times["joblib"].append(joblib)
            print(f"rep {rep}: basic {basic:.1f} s  joblib {joblib:.1f} s", flush=True)
    medians = {k: statistics.median(v) for k, v in times.items()}
    speedup = medians["basic"] / medians["joblib"]
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps({
        "what": "wall-clock seconds of one 8-condition Hydra multirun, basic launcher vs joblib, alternating repetitions",
        "episodes_per_condition": args.episodes, "jobs": args.jobs, "cores": os.cpu_count(),
        "seconds": times, "median_seconds": medians, "speedup": speedup, "goal": "speedup >= 1.7",
        "load_average_at_end": os.getloadavg(), "created": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
    }, indent=2) + "\n")
    print(f"joblib speed-up: {speedup:.2f}x")


if __name__ == "__main__":
    main()
