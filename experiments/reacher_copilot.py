"""The reacher's copilot flying the discrete Lunar Reacher alone, against random actions.

    python experiments/reacher_copilot.py [--checkpoint blendbench/assets/reacher_copilot.pt] [--episodes 100] [--seed 0]

Each policy flies `episodes` episodes of `lunarreacher` (the real terrain, the
target hidden from the copilot), episode k reset with seed `seed + k`, its own
action executed every step (arbitrator `ai`): the copilot greedy on its 7-value
view, the baseline a uniform random action from a generator seeded by the
episode's seed. Writes the success, crash and timeout rates, the mean return
(95% bootstrap interval), how many crashes left the screen (|x| >= 1) and where
the episodes flew (the share of steps at a target's heights, normalised y in
[0.54, 1.29], and the mean final height) to
experiments/results/reacher_copilot.json.
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import json  # noqa: E402
from datetime import datetime, timezone  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from blendbench.arbitrators import make_arbitrator  # noqa: E402
from blendbench.copilots.ddqn.copilot import Copilot  # noqa: E402
from blendbench.envs.core import SharedControlCore  # noqa: E402
from blendbench.envs.observations import copilot_views  # noqa: E402

RESULTS = Path(__file__).parent / "results"
TASK = "lunarreacher"
TARGET_BAND = (0.54, 1.29)  # the normalised heights a target's centre takes (envs/lunar_reacher.py)
OUTCOMES = ("success", "crash", "timeout")


def fly(choose, episodes: int, seed: int) -> dict:
    """Fly `episodes` episodes in lockstep lanes, `choose(states, rngs)` giving every live lane's action; their outcomes."""
    core = SharedControlCore([make_arbitrator({"name": "ai"}) for _ in range(episodes)], "paper", task=TASK)
    for k in range(episodes):
        core.reset(k, seed + k)
    rngs = [np.random.default_rng(seed + k) for k in range(episodes)]
    live, returns, steps, high = list(range(episodes)), np.zeros(episodes), np.zeros(episodes), np.zeros(episodes)
    outcomes, final = [""] * episodes, np.zeros((episodes, 2))
    while live:
        actions = choose(core.states[live], [rngs[k] for k in live])
        out = core.step(np.zeros(len(live), dtype=np.int64), actions, lanes=live)
        returns[live] += out.rewards
        steps[live] += 1
        high[live] += (TARGET_BAND[0] <= out.observations[:, 1]) & (out.observations[:, 1] <= TARGET_BAND[1])
        for j, k in enumerate(list(live)):
            if out.terminated[j] or out.truncated[j]:
                outcomes[k], final[k] = out.infos[j]["outcome"], out.observations[j, :2]
        live = [k for j, k in enumerate(live) if not (out.terminated[j] or out.truncated[j])]
    return _summary(outcomes, returns, steps, high, final, seed)


def _summary(outcomes, returns, steps, high, final, seed: int) -> dict:
    means = np.random.default_rng(seed).choice(returns, (10_000, len(returns))).mean(axis=1)
    return {
        **{f"{o}_rate": round(outcomes.count(o) / len(outcomes), 2) for o in OUTCOMES},
        "off_screen_rate": round(float(np.mean(np.abs(final[:, 0]) >= 1.0)), 2),  # the crashes that left the screen
        "mean_return": round(float(returns.mean()), 1),
        "mean_return_ci95": [round(float(q), 1) for q in np.percentile(means, [2.5, 97.5])],
        "mean_steps": round(float(steps.mean()), 1),
        "share_of_steps_at_target_heights": round(float(high.sum() / steps.sum()), 3),
        "mean_final_y": round(float(final[:, 1].mean()), 3),
    }


def greedy(copilot: Copilot):
    return lambda states, rngs: copilot.q_values_batch(copilot_views("paper", states, None)).argmax(axis=1)


def uniform_random(states, rngs):
    return np.array([int(rng.integers(6)) for rng in rngs])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--checkpoint", default="blendbench/assets/reacher_copilot.pt")
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    copilot = Copilot.load(args.checkpoint)
    report = {
        "task": f"{TASK} (the real terrain; blendbench scoring: +100 reached, -100 crash)",
        "episodes": args.episodes,
        "seeds": f"{args.seed}..{args.seed + args.episodes - 1}",
        "copilot": {"checkpoint": args.checkpoint, "command": copilot.metadata["command"], **fly(greedy(copilot), args.episodes, args.seed)},
        "random": {"policy": "a uniform random action each step", **fly(uniform_random, args.episodes, args.seed)},
        "created": datetime.now(timezone.utc).isoformat(timespec="seconds"),
    }
    out = RESULTS / "reacher_copilot.json"
    out.write_text(json.dumps(report, indent=2) + "\n")
    print(json.dumps(report, indent=2))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
