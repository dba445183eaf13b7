"""Training speed race: the paper's copilot trained by blendbench and by Stable-Baselines3's DQN.

    python benchmarks/train_speed.py [--preset paper|fast] [--seeds 0 1 2] [--max-steps 400000] [--loss l2|smooth_l1]

Both train on the same env (blendbench's flat variant, the lander's x hidden:
7 values), with the same 32-64-32-16 ReLU network, 8 landers stepped in one
process, the same seeds, until the paper's criterion (the last 100 training
episodes average >= 180) or `--max-steps` env steps. Hyperparameters are
conf/train.yaml's, mapped onto SB3 as closely as they go:

| blendbench (conf/train.yaml) | SB3 DQN |
|---|---|
| Adam lr 1e-3, gamma 0.99, batch 128, buffer 50k, learning starts 1000 | the same |
| 8 landers, 64 frames per batch, 16 updates per batch | DummyVecEnv x 8, train_freq=8 (64 frames), gradient_steps=16 |
| hard target copy every 250 updates (= 1000 env steps) | target_update_interval=1000 (env steps) |
| ε = max(0.01, 0.997^episodes), set per batch | the same rule, as SB3's exploration schedule, set per step |
| no gradient clipping | max_grad_norm=inf |
| **Double DQN, MSE loss** | **DQN, Huber loss** (SB3's DQN has no other) |

`--loss smooth_l1` gives blendbench SB3's Huber loss instead of the paper's MSE (results in
train_speed_smooth_l1.json); Double DQN stays (blendbench's trainer has no plain DQN).

`--preset fast` races conf/preset/fast.yaml (results in train_speed_fast.json). SB3 then runs
twice per seed: `sb3` gets every one of the preset's values it has a setting for, mapped as in
the table above (its lanes, frames and updates per batch, batch size, learning rate, ε decay,
target period and n-step returns, SB3's `n_steps`), and `sb3_prev` the values of the
previous fast preset (PREVIOUS_FAST: 32 lanes, 8 updates per 256 frames, 3-step returns),
which update half as often per env step. The ratio is against the faster of the two SB3
medians: SB3 configured as well as this search knows how. SB3 has no Double DQN and no
prioritized replay. The fast blendbench run is eager (the preset's compile=false: compiling
costs more than it saves at its update count); the paper run compiles, as before.

The fast preset pipelines (its pipeline=true, blendbench/copilots/ddqn/collection.py): a forked
worker process flies the next batch while the trainer learns on this one, so blendbench uses
the machine's two cores where SB3's DQN, which collects and learns in turn, uses one (with
torch on two threads SB3 was slower: 20.0 s against 14.7 s on seed 0, benchmarks/README.md).
So the fast race also runs `blendbench_one_core`, the preset with pipeline=false, and reports
its ratio beside the headline one; every row gives its CPU seconds (`cpu_s`) beside its wall clock.
Where the fast preset's batches were flown (collect_in=auto: in the worker only where two cores
are free at the start, collection.py) is each blendbench row's `collected`, and the report's
`ratio_blendbench_to_one_core_median_wall_s` is the pipelined preset's wall clock over the one-core run's.

`--no-sb3` (with `--preset fast`, where stable-baselines3 is not installed) races the preset against
its one-core run only (train_speed_fast_vs_one_core.json).

`--busy` keeps one core busy (a child process spinning) through the whole race, as a neighbour's
job would: results in the same file's `_busy` twin (train_speed_fast_vs_one_core_busy.json).

Each run is a child process of this one, one at a time, blendbench then SB3 for
each seed (interleaved, so machine drift hits both alike), torch on one thread per
process. The wall clock covers building the model and training (not the imports).
Writes medians over the seeds, and every run, to benchmarks/results/train_speed.json;
the goal is blendbench's median wall clock <= 0.67x SB3's.
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import statistics  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from datetime import datetime, timezone  # noqa: E402
from pathlib import Path  # noqa: E402

RESULTS = Path(__file__).parent / "results" / "train_speed.json"
WINDOW, TARGET = 100, 180.0
FRAMEWORKS = ("blendbench", "sb3")
SB3_PREVIOUS = "sb3_prev"  # --preset fast: SB3 also with the values of the fast preset before round 5 of the search
ONE_CORE = "blendbench_one_core"  # --preset fast: blendbench also with pipeline=false, collecting and learning in turn on one core
PREVIOUS_FAST = dict(n_steps=3, num_envs=32, frames_per_batch=256, updates_per_batch=8)


def run_blendbench(seed: int, max_steps: int, loss: str, preset: str, one_core: bool = False) -> dict:
    import torch

    from blendbench.copilots.ddqn.train import train_copilot
    from blendbench.copilots.ddqn.settings import TrainSettings

    torch.set_num_threads(1)
    settings = TrainSettings.defaults(preset).replace(seed=seed, max_env_steps=max_steps, progress=False)
    if preset == "paper":
        settings = settings.replace(loss=loss, compile=True)
    settings = settings.replace(pipeline=False) if one_core else settings
    start, cpu = time.perf_counter(), _cpu_s()
    result = train_copilot(settings)
    wall_s = time.perf_counter() - start
    return {**_row(wall_s, result.env_steps, result.returns, result.reached_criterion, _cpu_s() - cpu), "collected": result.collected}


def run_sb3(seed: int, max_steps: int, loss: str, preset: str, previous: bool = False) -> dict:
    import gymnasium as gym
    import numpy as np
    import torch
    from stable_baselines3 import DQN
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.vec_env import DummyVecEnv

    from blendbench.copilots.ddqn.settings import TrainSettings
    from blendbench.envs.lunar_lander import BlendLunarLander
    from blendbench.envs.observations import copilot_view_space, copilot_views

    torch.set_num_threads(1)
    s = TrainSettings.defaults(preset)
    s = s.replace(**PREVIOUS_FAST) if previous else s
    num_envs = s.num_envs

    class PaperView(gym.ObservationWrapper):
        def __init__(self, env):
            super().__init__(env)
            self.observation_space = copilot_view_space("paper", env.observation_space)

        def observation(self, obs):
            return copilot_views("paper", obs[None], [0])[0]

    class Episodes(BaseCallback):
        """Counts finished episodes (for ε), records their returns, stops at the criterion."""

        def __init__(self):
            super().__init__()
            self.returns, self.running, self.reached = [], np.zeros(num_envs), False

        def _on_step(self) -> bool:
            self.running += self.locals["rewards"]
            for i in np.flatnonzero(self.locals["dones"]):
                self.returns.append(float(self.running[i]))
                self.running[i] = 0.0
            self.reached = len(self.returns) >= WINDOW and np.mean(self.returns[-WINDOW:]) >= TARGET
            return not self.reached

    start, cpu = time.perf_counter(), _cpu_s()
    env = DummyVecEnv([lambda: PaperView(BlendLunarLander(flat=True))] * num_envs)
    env.seed(seed)  # lander i gets seed + i
    episodes = Episodes()
    model = DQN(
        "MlpPolicy",
        env,
        learning_rate=s.lr,
        buffer_size=s.buffer_size,
        learning_starts=s.learning_starts,
        batch_size=s.batch_size,
        gamma=s.gamma,
        train_freq=s.frames_per_batch // num_envs,
        gradient_steps=s.updates_per_batch,
        target_update_interval=s.target_update_interval * s.frames_per_batch // s.updates_per_batch,
        max_grad_norm=float("inf"),
        n_steps=s.n_steps,
        policy_kwargs={"net_arch": list(s.hidden)},
        seed=seed,
        device="cpu",
        verbose=0,
    )
    model.exploration_schedule = lambda _progress: max(s.eps_min, s.eps_init * s.eps_decay ** len(episodes.returns))
    model.learn(total_timesteps=max_steps, callback=episodes)
    wall_s = time.perf_counter() - start
    return _row(wall_s, model.num_timesteps, episodes.returns, episodes.reached, _cpu_s() - cpu)


def _cpu_s() -> float:
    """CPU seconds used so far by this process and its ended children (the pipelined trainer's worker)."""
    times = os.times()
    return times.user + times.system + times.children_user + times.children_system


def _row(wall_s: float, env_steps: int, returns: list[float], reached: bool, cpu_s: float) -> dict:
    mean100 = sum(returns[-WINDOW:]) / len(returns[-WINDOW:]) if returns else None
    return {
        "wall_s": round(wall_s, 1),
        "cpu_s": round(cpu_s, 1),  # both cores' seconds: more than wall_s where collecting ran beside learning
        "env_steps": env_steps,
        "steps_per_s": round(env_steps / wall_s, 1),
        "episodes": len(returns),
        "final_mean100": None if mean100 is None else round(mean100, 1),
        "reached_criterion": bool(reached),
        "load_avg_1min": round(os.getloadavg()[0], 2),  # at the run's end: about 1 on an idle 2-core machine, about 2 with a neighbour
    }


def child(framework: str, seed: int, max_steps: int, loss: str, preset: str) -> dict:
    """Run one training in a child process of this one; its result row."""
    command = [sys.executable, __file__, "--run", framework, "--seed", str(seed), "--max-steps", str(max_steps), "--loss", loss,
               "--preset", preset]
    out = subprocess.run(command, capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def summary(rows: list[dict]) -> dict:
    return {
        "median_wall_s": statistics.median(r["wall_s"] for r in rows),
        "median_cpu_s": statistics.median(r["cpu_s"] for r in rows),  # on a machine shared with others, steadier than the wall clock
        "median_env_steps": statistics.median(r["env_steps"] for r in rows),
        "median_steps_per_s": statistics.median(r["steps_per_s"] for r in rows),
        "median_episodes": statistics.median(r["episodes"] for r in rows),
        "reached_criterion": sum(r["reached_criterion"] for r in rows),
        "runs": rows,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--max-steps", type=int, default=400_000, help="env-step cap per run")
    parser.add_argument("--loss", choices=("l2", "smooth_l1"), default="l2",
                        help="blendbench's loss: l2 (MSE, the paper's) or smooth_l1 (Huber, SB3's); other results file")
    parser.add_argument("--preset", choices=("paper", "fast"), default="paper",
                        help="blendbench's preset (conf/preset/); fast: SB3 gets its values too; other results file")
    parser.add_argument("--no-sb3", action="store_true", help="--preset fast: race blendbench and its one-core run only (no SB3)")
    parser.add_argument("--busy", action="store_true", help="keep one core busy through the race (a spinning child); other results file")
    parser.add_argument("--run", choices=(*FRAMEWORKS, SB3_PREVIOUS, ONE_CORE), help=argparse.SUPPRESS)  # a child: one run, its row on stdout
    parser.add_argument("--seed", type=int, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.run:
        if args.run.startswith("blendbench"):
            row = run_blendbench(args.seed, args.max_steps, args.loss, args.preset, one_core=args.run == ONE_CORE)
        else:
            row = run_sb3(args.seed, args.max_steps, args.loss, args.preset, previous=args.run == SB3_PREVIOUS)
        print(json.dumps({"seed": args.seed, **row}))
        return

    frameworks = (*FRAMEWORKS, SB3_PREVIOUS, ONE_CORE) if args.preset == "fast" else FRAMEWORKS
    frameworks = tuple(f for f in frameworks if not (args.no_sb3 and f.startswith("sb3")))
    rows = {framework: [] for framework in frameworks}
    neighbour = subprocess.Popen([sys.executable, "-c", "while True: pass"]) if args.busy else None
    try:
        for seed in args.seeds:
            for framework in frameworks:
                rows[framework].append(child(framework, seed, args.max_steps, args.loss, args.preset))
                print(f"{framework} seed {seed}: {rows[framework][-1]}", flush=True)
                write_report(rows, args)  # after every run, so that a cut-short race keeps what it measured
    finally:
        if neighbour:
            neighbour.kill()
            neighbour.wait()


def write_report(rows: dict, args) -> None:
    results = {framework: summary(r) for framework, r in rows.items() if r}
    sb3 = [name for name in results if name.startswith("sb3")]
    fastest_sb3 = min(sb3, key=lambda name: results[name]["median_wall_s"]) if sb3 else None
    ratio, one_core = (_ratio(results, name, fastest_sb3) for name in ("blendbench", ONE_CORE))
    vs_one_core = _ratio(results, "blendbench", ONE_CORE if ONE_CORE in results else None)
    report = {
        "what": "wall clock to the paper's criterion (last-100 mean >= 180) or the step cap, flat variant, paper view, 32-64-32-16",
        "seeds": args.seeds,
        "max_steps": args.max_steps,
        "preset": args.preset,
        "blendbench_loss": args.loss if args.preset == "paper" else "the preset's",
        "complete": all(len(r) == len(args.seeds) for r in rows.values()),
        "ratio_blendbench_to_sb3_median_wall_s": None if ratio is None else round(ratio, 3),
        "ratio_one_core_to_sb3_median_wall_s": None if one_core is None else round(one_core, 3),  # --preset fast: pipeline=false
        "ratio_blendbench_to_one_core_median_wall_s": None if vs_one_core is None else round(vs_one_core, 3),
        "busy_core": args.busy,  # --busy: one core kept busy by a spinning process through the race
        "sb3_compared": fastest_sb3,  # the SB3 configuration with the lower median wall clock (fast: sb3 or sb3_prev)
        "sb3_prev_values": PREVIOUS_FAST if args.preset == "fast" else None,
        "goal": "ratio <= 0.67",
        **results,
        "machine": {"cpu": platform.processor() or platform.machine(), "cores": os.cpu_count(), "threads": 1},  # torch threads per process
        "versions": _versions(),
        "created": datetime.now(timezone.utc).isoformat(timespec="seconds"),
    }
    path = RESULTS.with_name("train_speed_fast.json") if args.preset == "fast" else RESULTS
    path = path if args.loss == "l2" else RESULTS.with_name(f"train_speed_{args.loss}.json")
    path = path.with_name(f"{path.stem}_vs_one_core.json") if args.no_sb3 else path
    path = path.with_name(f"{path.stem}_busy.json") if args.busy else path
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(report, indent=2) + "\n")
    if ratio is not None:
        walls = ", ".join(f"{name} {results[name]['median_wall_s']} s" for name in results)
        on_one_core = "" if one_core is None else f"; on one core (pipeline=false): ratio {one_core:.2f}"
        print(f"medians: {walls}{on_one_core}; against {fastest_sb3}: ratio {ratio:.2f}", flush=True)
    elif vs_one_core is not None:
        print(f"medians: blendbench {results['blendbench']['median_wall_s']} s, {ONE_CORE} {results[ONE_CORE]['median_wall_s']} s; "
              f"ratio {vs_one_core:.2f}", flush=True)


def _ratio(results: dict, name: str, sb3: str | None) -> float | None:
    """`name`'s median wall clock over the fastest SB3 configuration's, once both have run."""
    return results[name]["median_wall_s"] / results[sb3]["median_wall_s"] if name in results and sb3 else None


def _versions() -> dict:
    """The installed versions of the packages raced (None: not installed, as SB3 under --no-sb3 may be)."""
    from importlib.metadata import PackageNotFoundError, version

    def installed(name: str) -> str | None:
        try:
            return version(name)
        except PackageNotFoundError:
            return None

    return {name: installed(name) for name in ("blendbench", "stable-baselines3", "torch", "torchrl")}


if __name__ == "__main__":
    main()
