"""The published sweeps: Hydra multiruns of `blendbench`, one subprocess each, on any Hydra launcher (joblib by default).

The discrete lander's, each job upserting its rows into `<out>/lunarlander.csv` and
its episodes into `<out>/lunarlander-episodes/`:

1. every arbitrator of `conf/comparison/published.yaml` (bl, ai, hoai, Aβ at β 0.1..0.9,
   qblend at α 0..1) × every simulated pilot × the seeds, with the shipped copilot (training seed 0);
2. the paper's conditions (`conf/comparison/paper.yaml`: bl, ai, hoai, Aβ 0.3 / 0.5 / 0.7,
   qblend at the pilot's best α from sweep 1) with the copilot's other training seeds;
3. the same with the laggy pilot at `pilot.lag_prob=0.85`, beside a published anchor (`anchor.py`).

Another task's: its own comparison (`conf/comparison/<task>.yaml`) × its pilots × the seeds, with its
copilot's training seed 0; then the paper's conditions but qblend (`PAPER_CONDITIONS`) with the other
training seeds of `--copilot-seeds` that its copilot has shipped (`copilot.seed=k`).
A sweep of training seed 0 (sweep 1, the anchor's, another task's own) runs only when 0 is among them,
so that `--copilot-seeds 1,2,3,4` adds the other copilots to a published board without flying seed 0 again.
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
PAPER_CONDITIONS = ("comparison.conditions=[{name:bl},{name:ai},{name:hoai},"
                    "{name:abeta,beta:0.3},{name:abeta,beta:0.5},{name:abeta,beta:0.7}]")  # conf/comparison/paper.yaml's but qblend


@dataclass(frozen=True)
class SweepPlan:
    """What `blendbench-publish` sweeps (its command line's options)."""

    episodes: int
    seeds: str  # comma-separated
    jobs: int
    copilot_seeds: Sequence[int]  # the copilot's training seeds (0: the sweeps of the shipped copilot)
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
    if 0 in plan.copilot_seeds:
        _run_sweep(board, plan, plan.seeds, ["comparison=published", f"pilot={','.join(pilots)}"])
    records = read_store(store_path(board))
    others = ",".join(str(k) for k in plan.copilot_seeds if k != 0)
    for pilot in pilots:
        alpha = best_alpha(conditions_of(records, pilot))
        paper = ["comparison=paper", f"pilot={pilot}", f"alpha={alpha:g}"]
        if others:
            _run_sweep(board, plan, plan.copilot_eval_seeds, [*paper, f"copilot.seed={others}"])
        if pilot == ANCHOR_PILOT[0] and 0 in plan.copilot_seeds:
            _run_sweep(board, plan, plan.seeds, [*paper, *ANCHOR_PILOT[1]])


def shipped_seeds(task: Task, seeds: Sequence[int]) -> list[int]:
    """The training seeds among `seeds`, 0 left out, of which `task`'s own copilot (`conf/copilot/<task>.yaml`, or the
    file it names) has a shipped checkpoint."""
    from importlib.resources import files

    from omegaconf import OmegaConf

    from blendbench.copilots.common.checkpoints import shipped_checkpoint

    cfg = OmegaConf.load(files("blendbench.conf").joinpath("copilot", f"{task.name}.yaml"))
    while "name" not in cfg:  # a file that only names another (`defaults: [reacher, _self_]`)
        cfg = OmegaConf.load(files("blendbench.conf").joinpath("copilot", f"{cfg['defaults'][0]}.yaml"))
    return [k for k in seeds if k != 0 and shipped_checkpoint(cfg["name"], k).is_file()]


def task_pilots(task: Task) -> list[str]:
    """The published pilots that fly `task` (`Pilot.tasks`): all of them on the lander; optimal, noisy, laggy, noop, surrogate elsewhere."""
    from blendbench.pilots import pilot_registry

    return [p for p in PILOTS if pilot_registry.get(p).flies(task)]


def sweep_task(out_dir: Path, task: Task, pilots: Sequence[str] | None, plan: SweepPlan) -> None:
    """`task`'s sweeps into `out_dir/<task>.csv`: the lander's three, another task's two; `pilots` None: `task_pilots`."""
    board, pilots = out_dir / f"{task.name}.csv", list(pilots or task_pilots(task))
    if task == LANDER:
        run_sweeps(board, pilots, plan)
        return
    env = [f"env={task.name}", f"pilot={','.join(pilots)}"]
    if 0 in plan.copilot_seeds:
        _run_sweep(board, plan, plan.seeds, env)
    if others := shipped_seeds(task, plan.copilot_seeds):
        _run_sweep(board, plan, plan.copilot_eval_seeds, [*env, PAPER_CONDITIONS, f"copilot.seed={','.join(map(str, others))}"])
