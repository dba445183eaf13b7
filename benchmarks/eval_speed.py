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
The continuous lander (`env=lunarlander_continuous`), random [main, lateral] commands:
  (f) gymnasium's LunarLanderContinuous-v3 with random actions: uniform commands drawn up front in
      one numpy call (a Box's `action_space.sample()` costs about 60 µs a call, more than the step),
  (g) blendbench's shared-control core, batched: `bl` on every lane, a random pilot (one
      (lanes, 2) uniform draw a step) and a copilot that proposes (0, 0), the same seeds as (b),
  (h) for reference, blendbench's continuous lander alone (`step_landers`, one lander at a
      time) on pre-drawn random commands,
  (i) for reference, gymnasium's own `LunarLander.step` on those commands and blendbench's terrain.
Reports env steps/s (resets included), medians over the repetitions, and the ratios
to (a) (to (f) for the continuous ones); the goal is (c) >= 1.3 (a) (issue 25; #12's was 1.0, resolved at 0.85),
and the same for the continuous lander, (g) >= 1.0 (f). Writes benchmarks/results/eval_speed.json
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
from blendbench.copilots.ddqn.copilot import Copilot  # noqa: E402
from blendbench.envs.core import SharedControlCore  # noqa: E402
from blendbench.envs.lander_step import step_landers  # noqa: E402
from blendbench.envs.landers import make_lander  # noqa: E402
from blendbench.envs.lunar_lander import BlendLunarLander  # noqa: E402
from blendbench.envs.shared_control import SharedLunarLander  # noqa: E402
from blendbench.evaluation.batched import run_episodes_batched  # noqa: E402
from blendbench.evaluation.episode import run_episode  # noqa: E402
from blendbench.pilots import make_pilot  # noqa: E402
from blendbench.seeding import episode_seeds  # noqa: E402

RESULTS = Path(__file__).parent / "results" / "eval_speed.json"
ARBITRATOR = {"name": "abeta", "beta": 0.5}
PILOT = {"name": "laggy", "base": "optimal", "lag_prob": 0.8}
CONTINUOUS = "lunarlander_continuous"
CONTINUOUS_ARBITRATOR = {"name": "bl"}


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


def bare_gymnasium_continuous(steps: int, seed: int) -> float:
    env = gym.make("LunarLanderContinuous-v3")
    env.reset(seed=seed)
    commands = np.random.default_rng(seed).uniform(-1.0, 1.0, (steps, 2)).astype(np.float32)
    start = time.perf_counter()
    for command in commands:
        _, _, terminated, truncated, _ = env.step(command)
        if terminated or truncated:
            env.reset()
    return steps / (time.perf_counter() - start)


def random_flights(seeds, steps: int) -> list[tuple[int, np.ndarray]]:
    """A seed and `steps` uniform random commands for each flight (an episode ends early, on a crash or a landing)."""
    rng = np.random.default_rng(0)
    return [(seed, rng.uniform(-1.0, 1.0, (steps, 2))) for seed in seeds]


def continuous_lander_alone(flights) -> float:
    env = make_lander(CONTINUOUS)
    flights = [(seed, [tuple(c) for c in commands.tolist()]) for seed, commands in flights]
    steps = 0
    start = time.perf_counter()
    for seed, commands in flights:
        env.reset(seed=seed)
        for command in commands:
            steps += 1
            _, _, terminated, truncated, _ = step_landers([env], [command])
            if terminated[0] or truncated[0]:
                break
    return steps / (time.perf_counter() - start)


def gymnasium_continuous_step_alone(flights) -> float:
    env = make_lander(CONTINUOUS)
    steps = 0
    start = time.perf_counter()
    for seed, commands in flights:
        env.reset(seed=seed)
        env.steps = 0
        for command in commands:
            steps += 1
            _, _, terminated, _, _ = LunarLander.step(env, command)  # gymnasium's step on blendbench's terrain
            env.steps += 1
            if terminated or env.steps >= env.max_steps:
                break
    return steps / (time.perf_counter() - start)


def continuous_core(seeds, lanes: int) -> float:
    """The core's lanes flying `seeds` to their ends: each lane takes the next seed when its episode ends."""
    core = SharedControlCore([make_arbitrator(CONTINUOUS_ARBITRATOR) for _ in range(lanes)], task=CONTINUOUS)
    rng = np.random.default_rng(0)
    pending, active, steps = list(seeds), [], 0
    start = time.perf_counter()
    for lane in range(min(lanes, len(pending))):
        core.reset(lane, seed=pending.pop(0))
        active.append(lane)
    while active:
        out = core.step(rng.uniform(-1.0, 1.0, (len(active), 2)), np.zeros((len(active), 2)), lanes=None if len(active) == lanes else active)
        steps += len(active)
        ended = [lane for lane, te, tr in zip(active, out.terminated, out.truncated) if te or tr]
        for lane in ended:
            if pending:
                core.reset(lane, seed=pending.pop(0))
            else:
                active.remove(lane)
    return steps / (time.perf_counter() - start)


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
    parser.add_argument("--continuous-episodes", type=int, default=200, help="random flights a repetition for (g) to (i)")
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    copilot = Copilot.load(None)
    seeds = episode_seeds(0, args.episodes)
    continuous_seeds = episode_seeds(1, args.continuous_episodes)
    flights = random_flights(continuous_seeds, 1000)
    rates = {"a_gymnasium": [], "b_one_at_a_time": [], "c_batched": [], "d_lander_alone": [], "e_gymnasium_step_alone": [],
             "f_gymnasium_continuous": [], "g_continuous_core": [], "h_continuous_lander_alone": [], "i_gymnasium_continuous_step_alone": []}
    for rep in range(args.reps):
        rates["a_gymnasium"].append(bare_gymnasium(args.gym_steps, rep))
        b, single = one_at_a_time(copilot, seeds)
        c, batch = batched(copilot, seeds, args.lanes)
        rates["b_one_at_a_time"].append(b)
        rates["c_batched"].append(c)
        rates["d_lander_alone"].append(lander_alone(batch))
        rates["e_gymnasium_step_alone"].append(gymnasium_step_alone(batch))
        rates["f_gymnasium_continuous"].append(bare_gymnasium_continuous(args.gym_steps, rep))
        rates["g_continuous_core"].append(continuous_core(continuous_seeds, args.lanes))
        rates["h_continuous_lander_alone"].append(continuous_lander_alone(flights))
        rates["i_gymnasium_continuous_step_alone"].append(gymnasium_continuous_step_alone(flights))
        assert all(np.array_equal(x.executed_actions, y.executed_actions) for x, y in zip(single, batch)), "batched != one at a time"
        print(f"rep {rep}: " + "  ".join(f"{k[0]} {v[-1]:.0f}" for k, v in rates.items()) + " steps/s", flush=True)
    medians = {k: statistics.median(v) for k, v in rates.items()}
    ratios = {
        "b_over_a": medians["b_one_at_a_time"] / medians["a_gymnasium"],
        "c_over_a": medians["c_batched"] / medians["a_gymnasium"],
        "c_over_b": medians["c_batched"] / medians["b_one_at_a_time"],
        "d_over_a": medians["d_lander_alone"] / medians["a_gymnasium"],
        "e_over_a": medians["e_gymnasium_step_alone"] / medians["a_gymnasium"],
        "g_over_f": medians["g_continuous_core"] / medians["f_gymnasium_continuous"],
        "h_over_f": medians["h_continuous_lander_alone"] / medians["f_gymnasium_continuous"],
        "i_over_f": medians["i_gymnasium_continuous_step_alone"] / medians["f_gymnasium_continuous"],
    }
    # each repetition's own ratio, then their median: a repetition's cases run minutes apart at most, so load shared by
    # neighbours cancels (the continuous cases f..i run back to back)
    per_rep = {name: statistics.median(x / y for x, y in zip(rates[top], rates[bottom])) for name, (top, bottom) in {
        "c_over_a": ("c_batched", "a_gymnasium"),
        "g_over_f": ("g_continuous_core", "f_gymnasium_continuous"),
        "h_over_f": ("h_continuous_lander_alone", "f_gymnasium_continuous"),
        "i_over_f": ("i_gymnasium_continuous_step_alone", "f_gymnasium_continuous"),
    }.items()}
    result = {
        "what": "env steps/s, resets included; medians of interleaved repetitions on one core",
        "condition": {"arbitrator": ARBITRATOR, "pilot": PILOT, "copilot": "shipped paper copilot", "episodes": args.episodes, "lanes": args.lanes},
        "condition_continuous": {"env": CONTINUOUS, "arbitrator": CONTINUOUS_ARBITRATOR, "pilot": "uniform random commands",
                                 "copilot": "the command (0, 0)", "episodes": args.continuous_episodes, "lanes": args.lanes},
        "reps": args.reps,
        "steps_per_s": rates,
        "median_steps_per_s": medians,
        "ratios": ratios,
        "median_of_rep_ratios": per_rep,
        "goal": "c_over_a >= 1.3 (issue 25; #12: 1.0, resolved at 0.85)",
        "goal_continuous": "g_over_f >= 1.0",
        "machine": {"python": platform.python_version(), "processor": platform.processor() or platform.machine(), "cores": os.cpu_count()},
        "created": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
    }
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2) + "\n")
    print(" ".join(f"{k}={v:.2f}" for k, v in ratios.items()))
    print("median of each repetition's ratio: " + " ".join(f"{k}={v:.2f}" for k, v in per_rep.items()))


if __name__ == "__main__":
    main()
