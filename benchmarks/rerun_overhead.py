"""What recording every episode costs: evaluation with `logger=rerun` (file sink) against no logging.

One run times both on the same conditions and seeds, interleaved (the order alternates each
repetition, after one untimed warm-up of each), and compares the medians; the goal is at most
1.5x. A timed run covers everything the recording adds: opening the file with its blueprint,
the config, every episode's columns, and the flush and footer at the end. Writes
benchmarks/results/rerun_overhead.json and prints the ratio alone on its last line.

    .venv/bin/python benchmarks/rerun_overhead.py [--episodes 10] [--repeats 7]

The copilot is the shipped one (blendbench/assets/paper_copilot.pt) when it is there, else a
seeded random linear map (which is faster, so the recording's share of the time is larger).
"""

from __future__ import annotations

import argparse
import functools
import importlib.resources
import json
import os
import platform
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np
import rerun as rr
from omegaconf import OmegaConf

from blendbench.evaluation import condition as run
from blendbench.viewer import recording

ENV = {"name": "lunarlander", "flat": False, "throttle": 0.75, "max_steps": 1000}
PILOT = {"name": "laggy", "lag_prob": 0.8, "base": "optimal"}
CONDITIONS = [{"name": "hoai"}, {"name": "abeta", "beta": 0.5}, {"name": "qblend", "alpha": 0.5}]
SEED, GOAL = 0, 1.5
RESULTS = Path(__file__).parent / "results" / "rerun_overhead.json"
SHIPPED_COPILOT = importlib.resources.files("blendbench.assets") / "paper_copilot.pt"


class LinearCopilot:
    """A stand-in copilot: Q-values from a fixed random linear map of its 7-value view (one or a batch)."""

    view = "paper"
    name = "linear"

    def __init__(self, seed: int = 0):
        rng = np.random.default_rng(seed)
        self.weights, self.bias = rng.normal(size=(6, 7)), rng.normal(size=6)

    def q_values(self, observation: np.ndarray) -> np.ndarray:
        return self.weights @ observation + self.bias

    def q_values_batch(self, observations: np.ndarray) -> np.ndarray:
        return observations @ self.weights.T + self.bias


def load_copilot():
    if SHIPPED_COPILOT.is_file():
        from blendbench.copilots.ddqn.copilot import Copilot

        return Copilot.load(None)
    return LinearCopilot()


def evaluate(copilot, episodes: int, path: Path | None) -> tuple[float, int]:
    """Seconds to evaluate every condition, recording to `path` (None: no logging), and the steps flown."""
    logger = {"name": "rerun", "sink": "file", "path": str(path)} if path else {"name": "none"}
    cfg = OmegaConf.create({"seed": SEED, "episodes": episodes, "pilot": PILOT, "env": ENV, "logger": logger})
    start = time.perf_counter()
    steps = 0
    with recording(cfg, CONDITIONS) as recorder:
        for condition in CONDITIONS:
            log = functools.partial(recorder.log_episode, condition=condition) if recorder else None
            result = run.evaluate(run.Condition(ENV, PILOT, condition, seed=SEED, episodes=episodes, bootstrap=1000), copilot, on_episode=log)
            steps += sum(episode.steps for episode in result.episode_log)
    return time.perf_counter() - start, steps


def machine() -> dict:
    return {
        "platform": platform.platform(),
        "processor": platform.processor() or platform.machine(),
        "cpus": os.cpu_count(),
        "load_average_1min": os.getloadavg()[0],
        "python": platform.python_version(),
        "rerun_sdk": rr.__version__,
        "numpy": np.__version__,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=10, help="episodes per condition")
    parser.add_argument("--repeats", type=int, default=7, help="timed runs of each (at least 5)")
    args = parser.parse_args()
    copilot = load_copilot()
    times: dict[str, list[float]] = {"none": [], "file": []}
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp, "episodes.rrd")
        evaluate(copilot, args.episodes, None)  # warm-up, untimed
        evaluate(copilot, args.episodes, path)
        for repeat in range(max(args.repeats, 5)):
            for sink in ("none", "file") if repeat % 2 == 0 else ("file", "none"):
                seconds, steps = evaluate(copilot, args.episodes, path if sink == "file" else None)
                times[sink].append(seconds)
        size = path.stat().st_size
    medians = {sink: statistics.median(t) for sink, t in times.items()}
    ratio = medians["file"] / medians["none"]
    report = {
        "command": f"python benchmarks/rerun_overhead.py --episodes {args.episodes} --repeats {args.repeats}",
        "ratio": round(ratio, 4),
        "goal": GOAL,
        "median_s": medians,
        "times_s": times,
        "conditions": CONDITIONS,
        "pilot": PILOT["name"],
        "copilot": getattr(copilot, "name", type(copilot).__name__),
        "episodes_per_condition": args.episodes,
        "steps_per_run": steps,
        "file_bytes": size,
        "bytes_per_1000_steps": round(size / steps * 1000),
        "machine": machine(),
    }
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(report, indent=2) + "\n")
    print(f"no logging {medians['none']:.3f} s, rerun file {medians['file']:.3f} s (medians of {len(times['none'])}), {steps} steps")
    print(f"file: {size / 1e6:.2f} MB, {size / steps:.0f} bytes per step; written {RESULTS}")
    print(f"{ratio:.3f}")


if __name__ == "__main__":
    main()
