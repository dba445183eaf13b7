"""The seeded search that chose conf/preset/fast.yaml: candidates trained to the paper's criterion, timed.

    python benchmarks/tune_fast_preset.py [--seeds 10] [--max-steps 250000]

Each candidate is conf/preset/fast.yaml's starting point (BASE) with a few
changes, trained with the paper copilot's network, env, view and criterion
(last-100 training mean >= 180) on tuning seeds that the race
(benchmarks/train_speed.py, seeds 0-2) does not use, one run at a time on one
thread, in this process. Rounds 1-3 ran on seed 10 with torchrl's DQNLoss
(results/tune_fast_preset_dqnloss.json); rounds 4-6 on seeds 10-12 with
double_dqn.py (`--seeds 10 11 12 --only ...`); round 7 the same, pipelined. Writes every run and each candidate's median wall
clock to benchmarks/results/tune_fast_preset.json (after every run); the
fastest candidate that reached the criterion on every seed wins. A run that
misses the criterion counts as its wall clock at the cap, so it cannot win.
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import json  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
from datetime import datetime, timezone  # noqa: E402
from pathlib import Path  # noqa: E402

RESULTS = Path(__file__).parent / "results" / "tune_fast_preset.json"

# the search's starting point (changes to conf/train.yaml), then each candidate's changes to it
BASE = dict(loss="smooth_l1", n_steps=3, eps_decay=0.99, num_envs=16, frames_per_batch=128, updates_per_batch=8, batch_size=256, lr=0.002)
CANDIDATES = {
    "base": {},
    "upd4": dict(updates_per_batch=4),
    "upd4_lr3e-3": dict(updates_per_batch=4, lr=0.003),
    "nstep5": dict(n_steps=5),
    "prioritized": dict(replay="prioritized"),
    "target500": dict(target_update_interval=500),
    "eps0.98": dict(eps_decay=0.98),
    "lanes32": dict(num_envs=32, frames_per_batch=256, updates_per_batch=16),
    # round 2: the three changes that each beat `base` in round 1 (upd4_lr3e-3, eps0.98, lanes32), combined
    "upd4_lr3e-3_eps0.98": dict(updates_per_batch=4, lr=0.003, eps_decay=0.98),
    "lanes32_upd8_lr3e-3_eps0.98": dict(num_envs=32, frames_per_batch=256, updates_per_batch=8, lr=0.003, eps_decay=0.98),
    # round 3, after profiling round 2's winner (the update ~60% of the time, collection ~30%): fewer, larger updates; more lanes
    "lanes32_upd4_b512_lr3e-3_eps0.98": dict(num_envs=32, frames_per_batch=256, updates_per_batch=4, batch_size=512, lr=0.003,
                                            eps_decay=0.98),
    "lanes64_upd16_lr3e-3_eps0.98": dict(num_envs=64, frames_per_batch=512, updates_per_batch=16, lr=0.003, eps_decay=0.98),
    "lanes64_upd8_b512_lr3e-3_eps0.98": dict(num_envs=64, frames_per_batch=512, updates_per_batch=8, batch_size=512, lr=0.003,
                                            eps_decay=0.98),
    # round 4, after ddqn/loss.py made an update ~8x cheaper (collection now ~half the time; rounds 1-3 in
    # results/tune_fast_preset_dqnloss.json): more updates per env step, more lanes, on tuning seeds 10-12
    "lanes32_upd16_lr3e-3_eps0.98": dict(num_envs=32, frames_per_batch=256, updates_per_batch=16, lr=0.003, eps_decay=0.98),
    "lanes32_upd16_b128_lr3e-3_eps0.98": dict(num_envs=32, frames_per_batch=256, updates_per_batch=16, batch_size=128, lr=0.003,
                                             eps_decay=0.98),
    "lanes32_upd8_lr3e-3_eps0.97": dict(num_envs=32, frames_per_batch=256, updates_per_batch=8, lr=0.003, eps_decay=0.97),
    "lanes32_upd8_lr5e-3_eps0.98": dict(num_envs=32, frames_per_batch=256, updates_per_batch=8, lr=0.005, eps_decay=0.98),
    "lanes64_upd32_lr3e-3_eps0.98": dict(num_envs=64, frames_per_batch=512, updates_per_batch=32, lr=0.003, eps_decay=0.98),
    "lanes64_upd16_lr3e-3_eps0.97": dict(num_envs=64, frames_per_batch=512, updates_per_batch=16, lr=0.003, eps_decay=0.97),
    "lanes32_upd16_lr3e-3_eps0.97_nstep5": dict(num_envs=32, frames_per_batch=256, updates_per_batch=16, lr=0.003, eps_decay=0.97,
                                               n_steps=5),
    # round 5: round 4's two fastest (lanes64_upd32_lr3e-3_eps0.98, lanes32_upd16_lr3e-3_eps0.97_nstep5), combined
    "lanes64_upd32_lr3e-3_eps0.98_nstep5": dict(num_envs=64, frames_per_batch=512, updates_per_batch=32, lr=0.003, eps_decay=0.98,
                                               n_steps=5),
    "lanes64_upd32_lr3e-3_eps0.97_nstep5": dict(num_envs=64, frames_per_batch=512, updates_per_batch=32, lr=0.003, eps_decay=0.97,
                                               n_steps=5),
    # round 6, after profiling round 5's winner (updates ~half the time, mostly per-call overhead): fewer, larger updates;
    # a higher learning rate; more lanes
    "lanes64_upd16_b512_lr3e-3_eps0.98_nstep5": dict(num_envs=64, frames_per_batch=512, updates_per_batch=16, batch_size=512, lr=0.003,
                                                    eps_decay=0.98, n_steps=5),
    "lanes64_upd16_b512_lr5e-3_eps0.98_nstep5": dict(num_envs=64, frames_per_batch=512, updates_per_batch=16, batch_size=512, lr=0.005,
                                                    eps_decay=0.98, n_steps=5),
    "lanes64_upd32_lr5e-3_eps0.98_nstep5": dict(num_envs=64, frames_per_batch=512, updates_per_batch=32, lr=0.005, eps_decay=0.98,
                                               n_steps=5),
    "lanes128_upd32_b512_lr3e-3_eps0.98_nstep5": dict(num_envs=128, frames_per_batch=1024, updates_per_batch=32, batch_size=512,
                                                     lr=0.003, eps_decay=0.98, n_steps=5),
    # round 7, pipelined (ddqn/collection.py: the next batch flown in a second process while this one trains, so the time is
    # about the larger of collecting and learning): round 5's winner, round 6's closest, and fewer lanes or updates
    "lanes64_upd32_lr3e-3_eps0.98_nstep5_pipelined": dict(num_envs=64, frames_per_batch=512, updates_per_batch=32, lr=0.003,
                                                         eps_decay=0.98, n_steps=5, pipeline=True),
    "lanes64_upd16_b512_lr5e-3_eps0.98_nstep5_pipelined": dict(num_envs=64, frames_per_batch=512, updates_per_batch=16, batch_size=512,
                                                              lr=0.005, eps_decay=0.98, n_steps=5, pipeline=True),
    "lanes32_upd16_lr3e-3_eps0.98_nstep5_pipelined": dict(num_envs=32, frames_per_batch=256, updates_per_batch=16, lr=0.003,
                                                         eps_decay=0.98, n_steps=5, pipeline=True),
    "lanes64_upd24_lr3e-3_eps0.98_nstep5_pipelined": dict(num_envs=64, frames_per_batch=512, updates_per_batch=24, lr=0.003,
                                                         eps_decay=0.98, n_steps=5, pipeline=True),
}


def run(changes: dict, seed: int, max_steps: int) -> dict:
    """One training of the candidate `changes` on `seed`: its wall clock, env steps and whether it met the criterion."""
    from blendbench.copilots.ddqn.train import train_copilot
    from blendbench.copilots.ddqn.settings import TrainSettings

    from blendbench.errors import BlendbenchError

    settings = TrainSettings.defaults().replace(**{**BASE, **changes}, seed=seed, max_env_steps=max_steps, progress=False)
    start = time.perf_counter()
    try:
        result = train_copilot(settings)
    except BlendbenchError as err:  # a candidate this install cannot run (prioritized replay without torchrl's C++ part)
        return {"seed": seed, "error": str(err), "wall_s": None, "reached_criterion": False}
    return {
        "seed": seed,
        "wall_s": round(time.perf_counter() - start, 1),
        "env_steps": result.env_steps,
        "episodes": result.episodes,
        "final_mean100": round(result.mean100, 1),
        "reached_criterion": result.reached_criterion,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[10])
    parser.add_argument("--max-steps", type=int, default=250_000)
    parser.add_argument("--only", nargs="+", choices=list(CANDIDATES), help="run these candidates only")
    args = parser.parse_args()
    report = {"base": BASE, "seeds": args.seeds, "max_steps": args.max_steps, "candidates": {}}
    if args.only and RESULTS.is_file():  # add to the earlier runs of the same search
        report["candidates"] = json.loads(RESULTS.read_text())["candidates"]
    for name in args.only or CANDIDATES:
        rows = []
        for seed in args.seeds:
            rows.append(run(CANDIDATES[name], seed, args.max_steps))
            print(name, rows[-1], flush=True)
        report["candidates"][name] = {
            "changes": CANDIDATES[name],
            "median_wall_s": None if any(r["wall_s"] is None for r in rows) else statistics.median(r["wall_s"] for r in rows),
            "all_reached": all(r["reached_criterion"] for r in rows),
            "runs": rows,
        }
        _write(report)
    finished = {name: c for name, c in report["candidates"].items() if c["all_reached"]}
    best = min(finished, key=lambda name: finished[name]["median_wall_s"]) if finished else None
    report["fastest"] = best
    _write(report)
    print(f"fastest: {best}")


def _write(report: dict) -> None:
    report["load_avg_1_5_15"] = [round(x, 2) for x in os.getloadavg()]  # this machine is shared: about 1 when only this runs
    report["created"] = datetime.now(timezone.utc).isoformat(timespec="seconds")
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(report, indent=2) + "\n")


if __name__ == "__main__":
    main()
