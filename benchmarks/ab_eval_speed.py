"""A/B: the discrete lander's batched evaluation (abeta 0.5, laggy, the shipped copilot, 100 episodes) on two source trees.

    git worktree add --detach ../old <rev>
    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/ab_eval_speed.py ../old . --reps 5

Each repetition runs the old tree, then the new one, each in its own process
(PYTHONPATH puts the tree first), after a 20-episode warm-up; the ratio of each
repetition's steps/s is taken, then their median (the machine is shared and noisy).
Results: benchmarks/results/ab_eval_speed.json.
"""

import argparse
import json
import statistics
import subprocess
import sys
from pathlib import Path

CODE = r"""
import time
from blendbench.copilots.ddqn.copilot import Copilot
from blendbench.evaluation.condition import Condition, evaluate
copilot = Copilot.load()
env = {"name": "lunarlander", "flat": False, "throttle": 0.75, "max_steps": 1000}
pilot = {"name": "laggy", "lag_prob": 0.8, "base": "optimal"}
evaluate(Condition(env, pilot, {"name": "abeta", "beta": 0.5}, episodes=20, bootstrap=100), copilot)
start = time.perf_counter()
result = evaluate(Condition(env, pilot, {"name": "abeta", "beta": 0.5}, episodes=100, bootstrap=100), copilot)
print(sum(e.steps for e in result.episode_log) / (time.perf_counter() - start))
"""


def steps_per_s(tree: Path) -> float:
    env = {"PYTHONPATH": str(tree.resolve()), "OMP_NUM_THREADS": "1", "SDL_VIDEODRIVER": "dummy", "PATH": "/usr/bin:/bin"}
    out = subprocess.run([sys.executable, "-c", CODE], env=env, capture_output=True, text=True, check=True)
    return float(out.stdout.split()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old", type=Path)
    parser.add_argument("new", type=Path)
    parser.add_argument("--reps", type=int, default=5)
    args = parser.parse_args()
    old, new = [], []
    for _ in range(args.reps):
        old.append(steps_per_s(args.old))
        new.append(steps_per_s(args.new))
    ratios = [n / o for n, o in zip(new, old)]
    result = {"old": str(args.old), "new": str(args.new), "old_steps_per_s": old, "new_steps_per_s": new,
              "ratios_new_over_old": ratios, "median_ratio": statistics.median(ratios)}
    out = Path(__file__).parent / "results" / "ab_eval_speed.json"
    out.write_text(json.dumps(result, indent=1) + "\n")
    print(f"median ratio new/old {result['median_ratio']:.3f} (wrote {out})")


if __name__ == "__main__":
    main()
