"""Greedy scores of Reddy copilot checkpoints with their own pilot, as the cross-evaluation scores them.

    python experiments/copilot_alone.py LABEL=PATH [LABEL=PATH ...] [--pilot noop] [--episodes 100] [--seed 0]

Each checkpoint flies `episodes` seeded episodes of the real env with the pilot
(conf/pilot/<pilot>.yaml) under `qblend` at the α it was trained with (its
metadata's; α 0: the copilot alone), exactly as experiments/reddy_tables.py's
cross-evaluation does. Writes the mean reward (95% bootstrap interval) and the
success, crash and on-pad rates to experiments/results/copilot_alone_<pilot>.json.
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import json  # noqa: E402
from datetime import datetime, timezone  # noqa: E402
from pathlib import Path  # noqa: E402

from reddy_tables import config  # noqa: E402  (this folder is on sys.path when run as a script)
from blendbench.copilots.ddqn.copilot import Copilot  # noqa: E402
from blendbench.evaluation.condition import Condition, evaluate  # noqa: E402

RESULTS = Path(__file__).parent / "results"


def score(path: str, pilot: str, episodes: int, seed: int) -> dict:
    copilot = Copilot.load(path, view="reddy")
    alpha = copilot.metadata["alpha"] or 0.0
    result = evaluate(Condition(config("env/lunarlander.yaml"), config(f"pilot/{pilot}.yaml"), {"name": "qblend", "alpha": alpha},
                                seed=seed, episodes=episodes), copilot)
    s = result.summaries
    return {
        "checkpoint": path,
        "command": copilot.metadata["command"],
        "weights": copilot.metadata["weights"],
        "alpha": alpha,
        "reward": round(s["reward"].mean, 1),
        "reward_ci95": [round(s["reward"].ci_low, 1), round(s["reward"].ci_high, 1)],
        **{metric: round(s[metric].mean, 2) for metric in ("success_rate", "crash_rate", "pad_rate")},
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("checkpoints", nargs="+", help="LABEL=PATH")
    parser.add_argument("--pilot", default="noop")
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rows = {}
    for item in args.checkpoints:
        label, path = item.split("=", 1)
        rows[label] = score(path, args.pilot, args.episodes, args.seed)
        print(label, rows[label], flush=True)
    report = {"pilot": args.pilot, "episodes": args.episodes, "seed": args.seed, "env": "lunarlander (real env)", "scores": rows,
              "created": datetime.now(timezone.utc).isoformat(timespec="seconds")}
    out = RESULTS / f"copilot_alone_{args.pilot}.json"
    out.write_text(json.dumps(report, indent=2) + "\n")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
