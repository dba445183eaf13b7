"""The shipped continuous copilots (and the lander's expert) alone, on their real tasks: success, crash, timeout and on-pad rates, mean return.

    python experiments/continuous_copilots.py [--episodes 100] [--seed 0]

Each shipped SAC copilot (blendbench/assets/<task>_continuous_copilot.pt) flies
`episodes` episodes alone, greedy (its deterministic action tanh(loc)),
episode k reset with seed `seed + k` (seeds 0-99 by default), on the real task:
the continuous lander with its random pad and terrain (`flat=False`, the
distance to the pad in the reward), and the Lunar Reacher. A goal-blind copilot
cannot aim at the goal, so its success is coming to rest safely anywhere
(the lander: on-pad is the fraction that did so between the flags) or reaching
the target by chance (the reacher). The continuous lander's expert
(blendbench/assets/lander_continuous_expert.pt, IDA's, which sees the pad)
flies the same lander episodes. Rates with Wilson 95% intervals, the mean
return with a bootstrap 95% interval. Writes experiments/results/continuous_copilots.json.
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import json  # noqa: E402
import time  # noqa: E402
from datetime import datetime, timezone  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from blendbench.copilots.sac.actor import ContinuousCopilot, ContinuousExpert, shipped_continuous_checkpoint, shipped_continuous_expert  # noqa: E402
from blendbench.copilots.sac.greedy import greedy_episodes  # noqa: E402
from blendbench.stats.intervals import bootstrap_mean, wilson  # noqa: E402
from blendbench.provenance import git_commit  # noqa: E402

RESULTS = Path(__file__).parent / "results"


def score(task: str, episodes: int, seed: int, expert: bool = False) -> dict:
    """The shipped copilot of `task` (`expert`: the shipped continuous lander expert, on the full view)."""
    path = shipped_continuous_expert() if expert else shipped_continuous_checkpoint(task)
    copilot = (ContinuousExpert if expert else ContinuousCopilot).load(path)
    start = time.perf_counter()
    returns, outcomes, on_pad = greedy_episodes(copilot.actions_batch, task, False, episodes, seed, copilot.view)
    wall_s = time.perf_counter() - start
    low, high = bootstrap_mean(returns, np.random.default_rng(seed))
    row = {
        "checkpoint": str(path.relative_to(Path.cwd())) if path.is_relative_to(Path.cwd()) else str(path),
        "command": copilot.metadata["command"],
        "weights": copilot.metadata["weights"],
        "trained_env_steps": copilot.metadata["env_steps"],
        "mean_return": round(float(np.mean(returns)), 1),
        "mean_return_ci95": [round(low, 1), round(high, 1)],
    }
    for outcome in ("success", "crash", "timeout"):
        count = outcomes.count(outcome)
        row[f"{outcome}_rate"] = count / episodes
        row[f"{outcome}_rate_ci95"] = [round(v, 3) for v in wilson(count, episodes)]
    if task == "lunarlander_continuous":
        row["on_pad_rate"] = int(np.sum(on_pad)) / episodes
        row["on_pad_rate_ci95"] = [round(v, 3) for v in wilson(int(np.sum(on_pad)), episodes)]
    row["wall_s"] = round(wall_s, 1)
    return row


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    commit = git_commit()  # before the results file is rewritten
    scores = {}
    lander, real = "lunarlander_continuous", "random pad and terrain (flat=False)"
    for label, task, env, expert in (("lander", lander, real, False), ("reacher", "lunarreacher_continuous", "random targets", False), ("lander expert", lander, real, True)):
        scores[label] = {"task": task, "env": env, **score(task, args.episodes, args.seed, expert)}
        print(label, scores[label], flush=True)
    report = {
        "what": "each shipped continuous copilot alone, and the lander's expert, greedy (tanh of the actor's mean), on its real task",
        "episodes": args.episodes,
        "seeds": f"{args.seed}..{args.seed + args.episodes - 1}",
        "scores": scores,
        "commit": commit,
        "created": datetime.now(timezone.utc).isoformat(timespec="seconds"),
    }
    out = RESULTS / "continuous_copilots.json"
    out.write_text(json.dumps(report, indent=2) + "\n")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
