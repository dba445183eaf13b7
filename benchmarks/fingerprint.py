"""SHA-256 fingerprints of evaluated episodes and of short training runs: proof that a change moved no number.

    python benchmarks/fingerprint.py eval        # 8 conditions x lanes 1 and 16, 24 episodes each
    python benchmarks/fingerprint.py train       # 3,008-step runs: paper (eager, compiled), reddy (alpha 0.5, epsilon,
                                                 # Huber and clipping), full, and the fast preset (n-step; pipelined and not)
    python benchmarks/fingerprint.py trainspeed  # the training loop's env steps/s, with and without updates

Run it on two checkouts (the other one with `PYTHONPATH=<its folder>`) and diff the outputs: each line hashes
every episode's states, actions, sources, rewards, Q-values and outcome (eval), or the final weights and the
episode returns (train).
"""

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")

import hashlib  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
import numpy as np  # noqa: E402

import blendbench  # noqa: E402

from blendbench.copilots.ddqn.copilot import Copilot  # noqa: E402
from blendbench.copilots.ddqn.train import train_copilot  # noqa: E402
from blendbench.copilots.ddqn.settings import TrainSettings  # noqa: E402
from blendbench.evaluation.condition import Condition, evaluate  # noqa: E402

LAGGY = {"name": "laggy", "base": {"name": "optimal"}, "lag_prob": 0.8}
NOISY = {"name": "noisy", "base": {"name": "optimal"}, "noise_prob": 0.15}
CONDITIONS = [  # (copilot, pilot, arbitrator)
    ("paper", LAGGY, {"name": "abeta", "beta": 0.5}),
    ("paper", NOISY, {"name": "qblend", "alpha": 0.5}),
    ("paper", {"name": "noop"}, {"name": "hoai"}),
    ("paper", {"name": "sensor"}, {"name": "bl"}),
    ("paper", {"name": "optimal"}, {"name": "ai"}),
    ("paper", {"name": "trained"}, {"name": "abeta", "beta": 0.3}),
    ("reddy_laggy", LAGGY, {"name": "qblend", "alpha": 0.3}),
    ("paper", {"name": "noisy", "base": {"name": "trained"}}, {"name": "hoai"}),
]
TRAININGS = [  # (preset, view, pilot, alpha, flat, other changes)
    ("paper", "paper", None, None, True, {}),
    ("paper", "paper", None, None, True, {"compile": True}),
    ("paper", "reddy", LAGGY, 0.5, True, {}),
    ("paper", "reddy", NOISY, None, True, {}),
    ("paper", "reddy", LAGGY, 0.7, False, {"loss": "smooth_l1", "grad_clip": 10.0, "hidden": [64, 64], "target_update_interval": 20}),
    ("paper", "full", None, None, False, {}),
    ("fast", "paper", None, None, True, {}),
    ("fast", "paper", None, None, True, {"pipeline": False}),  # (not in checkouts before the pipeline)
]
TINY = dict(num_envs=2, frames_per_batch=64, learning_starts=64, batch_size=32, progress=False)


def evaluations() -> None:
    for name, pilot, arbitrator in CONDITIONS:
        copilot = Copilot.load(None) if name == "paper" else Copilot.from_config({"name": name, "observation": "reddy", "checkpoint": None})
        for lanes in (1, 16):
            result = evaluate(Condition({"name": "lunarlander"}, pilot, arbitrator, seed=3, episodes=24, bootstrap=10), copilot, lanes=lanes)
            digest = hashlib.sha256()
            for e in result.episode_log:
                for array in (e.states, e.pilot_actions, e.copilot_actions, e.executed_actions, e.sources, e.rewards, e.q_values):
                    digest.update(np.ascontiguousarray(array).tobytes())
                digest.update(f"{e.outcome}{e.on_pad}{e.params}".encode())
            print(name, pilot["name"], arbitrator, lanes, digest.hexdigest()[:16], flush=True)


def trainings() -> None:
    for preset, view, pilot, alpha, flat, changes in TRAININGS:
        settings = TrainSettings.defaults(preset).replace(**TINY, max_env_steps=3000, alpha=alpha, flat=flat, **changes)
        result = train_copilot(settings, view=view, pilot=pilot)
        digest = hashlib.sha256()
        for key in sorted(result.state_dict):
            digest.update(result.state_dict[key].numpy().tobytes())
        digest.update(str(result.returns).encode())
        print(preset, view, alpha, changes, result.env_steps, result.episodes, digest.hexdigest()[:16], flush=True)


def training_speed() -> None:
    for updates in (0, None):  # collection alone, then conf/train.yaml's updates
        changes = {"updates_per_batch": 0} if updates == 0 else {}
        settings = TrainSettings.defaults().replace(max_env_steps=12800, progress=False, target_mean=None, **changes)
        start = time.perf_counter()
        result = train_copilot(settings)
        label = "no updates" if updates == 0 else "updates"
        print(label, result.env_steps, f"{result.env_steps / (time.perf_counter() - start):.0f} env steps/s", flush=True)


if __name__ == "__main__":
    what = sys.argv[1] if len(sys.argv) > 1 else "eval"
    {"eval": evaluations, "train": trainings, "trainspeed": training_speed}[what]()
    print(f"# blendbench from {os.path.dirname(blendbench.__file__)}", flush=True)
