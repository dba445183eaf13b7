"""The published sweeps: Hydra multiruns of `blendbench`, one subprocess each, on any Hydra launcher (joblib by default).

The discrete lander's, each job upserting its rows into `<out>/lunarlander.csv` and
its episodes into `<out>/lunarlander-episodes/`:

1. every arbitrator of `conf/comparison/published.yaml` (bl, ai, hoai, Aβ at β 0.1..0.9,
   qblend at α 0..1) × every simulated pilot × the seeds, with the shipped copilot (training seed 0);
2. the paper's conditions (`conf/comparison/paper.yaml`: bl, ai, hoai, Aβ 0.3 / 0.5 / 0.7,
   qblend at the pilot's best α from sweep 1) with the copilot's other training seeds;
3. the same with the laggy pilot at `pilot.lag_prob=0.85`, beside a published anchor (`anchor.py`).

Another task's: its own comparison (`conf/comparison/<task>.yaml`) × its pilots × the seeds.
Each sweep prints a line when it starts and when it ends (with its time). The launcher is
`SweepPlan.launcher`, Hydra overrides (`hydra/launcher=submitit_slurm hydra.launcher.partition=cpu`,
docs/scaling.md); Hydra's sweep folder (the launcher's logs) is made beside the board, so that a cluster's
jobs, which see the board's file system, see it too, and removed when the sweep ends.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from blendbench.errors import BlendbenchError
from blendbench.reports.selection import PILOTS, best_alpha, conditions_of
from blendbench.results.episode_store import read_store, store_path
from blendbench.tasks import LANDER, Task

ANCHOR_PILOT = ("laggy", ["pilot.lag_prob=0.85"])


@dataclass(frozen=True)
class SweepPlan:
    """What `blendbench-publish` sweeps (its command line's options)."""

    episodes: int
    seeds: str  # comma-separated
    jobs: int
    copilot_seeds: Sequence[int]  # the paper copilot's training seeds
    copilot_eval_seeds: str  # the seeds its other training seeds fly
    launcher: Sequence[str] = ()  # Hydra overrides choosing the launcher; () is joblib with `jobs` workers

    @property
    def launcher_overrides(self) -> list[str]:
        return list(self.launcher) or ["hydra/launcher=joblib", f"hydra.launcher.n_jobs={self.jobs}"]


def sweep_command(board: Path, plan: SweepPlan, seeds: str, sweep_dir: Path, overrides: Sequence[str]) -> list[str]:
    """A Hydra multirun of `blendbench` on `plan`'s launcher, writing to `board` (and its per-episode folder)."""
    blendbench = Path(sys.executable).with_name("blendbench")
    return [
        str(blendbench), "-m", *plan.launcher_overrides, f"hydra.sweep.dir={sweep_dir}",
        *overrides, f"seed={seeds}", f"episodes={plan.episodes}", f"leaderboard.path={board.resolve()}", "progress=false",
    ]


def _run_sweep(board: Path, plan: SweepPlan, seeds: str, overrides: Sequence[str]) -> None:
    what = " ".join(overrides)
    print(f"sweep: {what} seed={seeds} episodes={plan.episodes} -> {board}", flush=True)
    start = time.perf_counter()
    board.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix=".blendbench-sweep-", dir=board.parent) as sweep_dir:
        done = subprocess.run(sweep_command(board, plan, seeds, Path(sweep_dir), overrides))
    if done.returncode != 0:
        raise BlendbenchError(f"the sweep {what} failed (exit status {done.returncode}); the leaderboard keeps every row written so far")
    print(f"sweep done in {time.perf_counter() - start:.0f} s: {what}", flush=True)


def run_sweeps(board: Path, pilots: Sequence[str], plan: SweepPlan) -> None:
    """The discrete lander's three sweeps (the module's docstring)."""
    _run_sweep(board, plan, plan.seeds, ["comparison=published", f"pilot={','.join(pilots)}"])
    records = read_store(store_path(board))
    others = ",".join(str(k) for k in plan.copilot_seeds if k != 0)
    for pilot in pilots:
        alpha = best_alpha(conditions_of(records, pilot))
        paper = ["comparison=paper", f"pilot={pilot}", f"alpha={alpha:g}"]
        if others:
            _run_sweep(board, plan, plan.copilot_eval_seeds, [*paper, f"copilot.seed={others}"])
        if pilot == ANCHOR_PILOT[0]:
            _run_sweep(board, plan, plan.seeds, [*paper, *ANCHOR_PILOT[1]])


def task_pilots(task: Task) -> list[str]:
    """The published pilots that fly `task` (`Pilot.tasks`): all of them on the lander; optimal, noisy, laggy, noop, surrogate elsewhere."""
    from blendbench.pilots import pilot_registry

    return [p for p in PILOTS if pilot_registry.get(p).flies(task)]


def sweep_task(out_dir: Path, task: Task, pilots: Sequence[str] | None, plan: SweepPlan) -> None:
    """`task`'s sweeps into `out_dir/<task>.csv`: the lander's three, another task's one; `pilots` None: `task_pilots`."""
    board, pilots = out_dir / f"{task.name}.csv", list(pilots or task_pilots(task))
    if task == LANDER:
        run_sweeps(board, pilots, plan)
    else:
        _run_sweep(board, plan, plan.seeds, [f"env={task.name}", f"pilot={','.join(pilots)}"])
