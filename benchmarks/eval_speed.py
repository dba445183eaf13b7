"""Evaluation speed: bare gymnasium, blendbench one episode at a time, blendbench batched.

    python benchmarks/eval_speed.py [--reps 5] [--episodes 40] [--lanes 16]

Measures, in one process pinned to one core, interleaved repetition by repetition:
  (a) gymnasium's LunarLander-v3 with random actions (the floor: Box2D's own cost),
  (b) blendbench evaluating abeta beta=0.5 with the laggy pilot and the shipped DDQN
      copilot, one episode at a time (`run_episode`, through the PettingZoo API),
  (c) the same episodes batched (`run_episodes_batched`),
  (d) for reference, blendbench's lander alone (`BlendLunarLander.step`, blendbench's own step, one
      lander at a time) replaying (c)'s executed actions on the same seeds: the env's own cost on those
      very trajectories, with no pilot, copilot or arbitrator;
  (e) for reference, gymnasium's own `LunarLander.step` replaying (c)'s engine commands on the same
      terrain: what (d) cost when blendbench's lander was built on gymnasium's step.
Reports env steps/s (resets included), medians over the repetitions, and the ratios
to (a); the goal is (c) >= 1.0 (a) (the issue is resolved at 0.85). Writes benchmarks/results/eval_speed.json
and prints the ratios on its last line.
"""

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import gymnasium as gym  # noqa: E402
import numpy as np  # noqa: E402
from gymnasium.envs.box2d.lunar_lander import LunarLander  # noqa: E402

from blendbench.arbitrators import make_arbitrator  # noqa: E402
from blendbench.copilots.copilot import Copilot  # noqa: E402
from blendbench.envs.lunar_lander import BlendLunarLander  # noqa: E402
from blendbench.envs.shared_control import SharedLunarLander  # noqa: E402
from blendbench.evaluation.batched import run_episodes_batched  # noqa: E402
from blendbench.evaluation.episode import run_episode  # noqa: E402
from blendbench.pilots import make_pilot  # noqa: E402
from blendbench.seeding import episode_seeds  # noqa: E402

RESULTS = Path(__file__).parent / "results" / "eval_speed.json"
ARBITRATOR = {"name": "abeta", "beta": 0.5}
PILOT = {"name": "laggy", "base": "optimal", "lag_prob": 0.8}


def bare_gymnasium(steps: int, seed: int) -> float:
    env = gym.make("LunarLander-v3")
    env.reset(seed=seed)
    env.action_space.seed(seed)
    start = time.perf_counter()
    for _ in range(steps):
        _, _, terminated, truncated, _ = env.step(env.action_space.sample())
        if terminated or truncated:
            env.reset()
    return steps / (time.perf_counter() - start)


def lander_alone(episodes) -> float:
    env = BlendLunarLander()
    replays = [(e.seed, e.executed_actions.tolist()) for e in episodes]
    start = time.perf_counter()
    for seed, actions in replays:
        env.reset(seed=seed)
        for action in actions:
            env.step(action)
    return sum(len(a) for _, a in replays) / (time.perf_counter() - start)


def gymnasium_step_alone(episodes) -> float:
    env = BlendLunarLander()
    replays = [(e.seed, [env.continuous_command(a) for a in e.executed_actions.tolist()]) for e in episodes]
    start = time.perf_counter()
    for seed, commands in replays:
        env.reset(seed=seed)
        for command in commands:
            LunarLander.step(env, command)  # gymnasium's step on blendbench's terrain, nothing of blendbench's around it
    return sum(len(c) for _, c in replays) / (time.perf_counter() - start)


def one_at_a_time(copilot, seeds) -> tuple[float, list]:
    env, pilot = SharedLunarLander(make_arbitrator(ARBITRATOR)), make_pilot(PILOT)
    start = time.perf_counter()
    episodes = [run_episode(env, pilot, copilot, s) for s in seeds]
    return sum(e.steps for e in episodes) / (time.perf_counter() - start), episodes


def batched(copilot, seeds, lanes: int) -> tuple[float, list]:
    start = time.perf_counter()
    episodes = run_episodes_batched(lambda: SharedLunarLander(make_arbitrator(ARBITRATOR)), lambda: make_pilot(PILOT), copilot, seeds, lanes)
    return sum(e.steps for e in episodes) / (time.perf_counter() - start), episodes


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reps", type=int, default=5)
    parser.add_argument("--episodes", type=int, default=40)
    parser.add_argument("--lanes", type=int, default=16)
    parser.add_argument("--gym-steps", type=int, default=20_000)
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    copilot = Copilot.load(None)
    seeds = episode_seeds(0, args.episodes)
    rates = {"a_gymnasium": [], "b_one_at_a_time": [], "c_batched": [], "d_lander_alone": [], "e_gymnasium_step_alone": []}
    for rep in range(args.reps):
        rates["a_gymnasium"].append(bare_gymnasium(args.gym_steps, rep))
        b, single = one_at_a_time(copilot, seeds)
        c, batch = batched(copilot, seeds, args.lanes)
        rates["b_one_at_a_time"].append(b)
        rates["c_batched"].append(c)
        rates["d_lander_alone"].append(lander_alone(batch))
        rates["e_gymnasium_step_alone"].append(gymnasium_step_alone(batch))
        assert all(np.array_equal(x.executed_actions, y.executed_actions) for x, y in zip(single, batch)), "batched != one at a time"
        print(f"rep {rep}: " + "  ".join(f"{k[0]} {v[-1]:.0f}" for k, v in rates.items()) + " steps/s", flush=True)
    medians = {k: statistics.median(v) for k, v in rates.items()}
    ratios = {
        "b_over_a": medians["b_one_at_a_time"] / medians["a_gymnasium"],
        "c_over_a": medians["c_batched"] / medians["a_gymnasium"],
        "c_over_b": medians["c_batched"] / medians["b_one_at_a_time"],
        "d_over_a": medians["d_lander_alone"] / medians["a_gymnasium"],
        "e_over_a": medians["e_gymnasium_step_alone"] / medians["a_gymnasium"],
    }
    result = {
        "what": "env steps/s, resets included; medians of interleaved repetitions on one core",
        "condition": {"arbitrator": ARBITRATOR, "pilot": PILOT, "copilot": "shipped paper copilot", "episodes": args.episodes, "lanes": args.lanes},
        "reps": args.reps,
        "steps_per_s": rates,
        "median_steps_per_s": medians,
        "ratios": ratios,
        "goal": "c_over_a >= 1.0 (resolved at 0.85)",
        "machine": {"python": platform.python_version(), "processor": platform.processor() or platform.machine(), "cores": os.cpu_count()},
        "created": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
    }
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2) + "\n")
    print(" ".join(f"{k}={v:.2f}" for k, v in ratios.items()))


if __name__ == "__main__":
    main()
