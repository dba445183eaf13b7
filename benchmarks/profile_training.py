"""Where a training run's time goes: cProfile of `train_copilot` with a preset, no criterion.

    python benchmarks/profile_training.py [--preset fast] [--steps 60000] [--one-core]

Writes the 45 most expensive calls by cumulative time to
benchmarks/results/profile_<preset>.txt. The profiler inflates Python calls, so
read the shares, not the seconds. It sees this process only: with the fast
preset's pipeline that is the learner, and the time it waits for the worker's
batches is `ddqn/collection.py:...(receive)`. `--one-core` profiles the run with
pipeline=false instead (profile_<preset>_one_core.txt), collecting included.
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import cProfile  # noqa: E402
import io  # noqa: E402
import pstats  # noqa: E402
from pathlib import Path  # noqa: E402

from blendbench.copilots.ddqn.train import train_copilot  # noqa: E402
from blendbench.copilots.ddqn.settings import TrainSettings  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--preset", default="fast")
    parser.add_argument("--steps", type=int, default=60_000)
    parser.add_argument("--one-core", action="store_true", help="pipeline=false: collecting and learning in this process")
    args = parser.parse_args()
    settings = TrainSettings.defaults(args.preset).replace(seed=0, max_env_steps=args.steps, progress=False, target_mean=None)
    settings = settings.replace(pipeline=False) if args.one_core else settings
    profile = cProfile.Profile()
    result = profile.runcall(train_copilot, settings)
    text = io.StringIO()
    print(f"preset {args.preset}, pipeline={settings.pipeline}: {result.env_steps} env steps, {result.wall_s:.1f} s under the profiler",
          file=text)
    pstats.Stats(profile, stream=text).sort_stats("cumulative").print_stats(45)
    out = Path(__file__).parent / "results" / f"profile_{args.preset}{'_one_core' if args.one_core else ''}.txt"
    out.write_text(text.getvalue())
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
