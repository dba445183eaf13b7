"""One table of every job of a `blendbench -m` sweep, printed once the launcher returns (a Hydra callback).

Each job of a sweep leaves a file in its own Hydra folder (the sweep folder's
job folder): its conditions' cells as `table.py` formats them, their labels'
terms, and where it wrote its board and records; or, for a job refused or
failed, why (`keep_sweeping`: the other jobs still run). `SweepTable`, named in
conf/config.yaml's `hydra.callbacks`, runs in the launching process after the
launcher (basic, joblib, submitit, Ray) returns; it reads those files and prints
one table per task, each line named by its job and every term of its condition
that not all lines share, then which jobs gave no row and why, and where the
boards and records are. Where no job folder is on this machine (a cluster's
jobs, with no shared file system), it says so in one line instead.

A sweep with a refused job ends with status 2 (one `blendbench: error:` line on
stderr), with a failed one with status 1. Where every job was refused, only the
refusal is printed, and the job folders are taken back, as a refused run's are
(`run_dirs.py`).
"""

from __future__ import annotations

import functools
import json
import sys
import traceback
from pathlib import Path
from typing import Any

from hydra.experimental.callback import Callback
from omegaconf import DictConfig

from blendbench.errors import BlendbenchError

JOB_FILE = "blendbench-job.json"
RAN, REFUSED, FAILED = "ran", "refused", "failed"


def leave_job_file(results: list, board: Path | None, store: Path | None) -> None:
    """In a sweep's job, write what the combined table needs (the cells, labels and paths of `results`) into its folder."""
    from blendbench.cli.table import cells

    conditions = [{"terms": _terms(r), "cells": cells(r)} for r in results]
    _write_job_file({"status": RAN, "env": results[0].env, "board": _text(board), "store": _text(store), "conditions": conditions})


def keep_sweeping(job):
    """Decorate a Hydra job: in a sweep, a refused or failed job leaves why in its job file (a failure also its traceback
    on stderr), and the sweep goes on."""

    @functools.wraps(job)
    def wrapped(cfg):
        if not _in_sweep():
            return job(cfg)
        try:
            return job(cfg)
        except BlendbenchError as err:  # said once, by the sweep's table (several jobs may share it)
            _write_job_file({"status": REFUSED, "why": str(err)})
        except Exception as err:  # noqa: BLE001 - a bug: its traceback on stderr, one line in the table
            traceback.print_exc()
            _write_job_file({"status": FAILED, "why": " ".join(f"{type(err).__name__}: {err}".split())})

    return wrapped


class SweepTable(Callback):
    """Hydra's callback that prints the sweep's combined table (module docstring)."""

    def on_multirun_end(self, config: DictConfig, **kwargs: Any) -> None:
        from blendbench.cli.console import print_whole

        sweep = Path(str(config.hydra.sweep.dir))
        jobs = _job_folders(sweep)
        if not jobs:
            launcher = str(config.hydra.launcher.get("_target_", "")).rsplit(".", 1)[-1]
            print_whole(f"sweep: no job folder under {sweep} on this machine ({launcher}: the jobs ran elsewhere), so no combined table")
            return
        outcomes = {job: _read_job_file(folder) for job, folder in jobs.items()}
        statuses = [o.get("status") for o in outcomes.values()]
        if set(statuses) == {REFUSED}:
            _refused(outcomes, jobs, config)
        print_whole(combined_table(outcomes, sweep))
        stopped = [job for job, status in zip(outcomes, statuses) if status != RAN]
        if stopped:
            print(f"blendbench: error: {len(stopped)} of {len(jobs)} job(s) gave no row (#{', #'.join(stopped)}): see the table's last lines", file=sys.stderr)
            sys.exit(2 if set(statuses) <= {RAN, REFUSED} else 1)


def _refused(outcomes: dict[str, dict], jobs: dict[str, Path], config: DictConfig) -> None:
    """Every job refused: each distinct refusal on one line, the job folders taken back, exit status 2."""
    from blendbench.cli.run_dirs import remove_run_folder

    for why in dict.fromkeys(o["why"] for o in outcomes.values()):
        print(f"blendbench: error: {why}", file=sys.stderr)
    for folder in jobs.values():
        remove_run_folder(folder, {str(config.hydra.output_subdir), f"{config.hydra.job.name}.log", JOB_FILE})
    sys.exit(2)


def combined_table(outcomes: dict[str, dict], sweep: Path) -> str:
    """The tables of the jobs that ran (one per task), the jobs that gave no row, and where the boards and records are."""
    from blendbench.cli.table import render

    ran = {job: o for job, o in outcomes.items() if o.get("status") == RAN}
    blocks = []
    for env in dict.fromkeys(o["env"] for o in ran.values()):
        lines = [(job, c) for job, o in ran.items() if o["env"] == env for c in o["conditions"]]
        shared = set.intersection(*(set(c["terms"]) for _, c in lines))
        names = [" ".join([f"#{job}", *(t for t in c["terms"] if t not in shared or t.startswith("arbitrator="))]) for job, c in lines]
        title = f"sweep {sweep}: {len(lines)} condition(s) from {len(ran)} of {len(outcomes)} job(s); shared: " + " ".join(t for t in lines[0][1]["terms"] if t in shared)
        blocks.append(render(env, title, names, [c["cells"] for _, c in lines]))
    blocks += [f"#{job} gave no row: {o.get('status', 'ended without a result')}{': ' + o['why'] if 'why' in o else ''}" for job, o in outcomes.items() if job not in ran]
    blocks += _where(ran.values())
    return "\n".join(blocks)


def _where(ran) -> list[str]:
    """Where the jobs that ran wrote their boards and records, and the command that compares each board's folder."""
    lines = []
    for board, store in dict.fromkeys((o["board"], o["store"]) for o in ran):
        if board is None:
            lines.append("leaderboard: none written (leaderboard.write=false), so blendbench-compare has nothing to read")
            continue
        records = f"; episode records: {store}" if store else " (no episode records: leaderboard.episodes=false)"
        lines.append(f"leaderboard: {board}{records}; paired comparisons: blendbench-compare {Path(board).parent}")
    return lines


def _terms(result) -> list[str]:
    """Every term of `result`'s full label: its condition text, its seed, and its checkpoint's hash."""
    sha = [f"copilot_sha={result.identity.copilot_sha}"] if result.identity.copilot_sha else []
    return [*result.identity.condition.split(" "), f"seed={result.seed}", *sha]


def _job_folders(sweep: Path) -> dict[str, Path]:
    """Job number (its folder's name) -> folder, of every Hydra job folder directly under `sweep`, in job order."""
    folders = [p.parent.parent for p in sweep.glob("*/.hydra/overrides.yaml")]
    return {f.name: f for f in sorted(folders, key=lambda f: (not f.name.isdigit(), int(f.name) if f.name.isdigit() else 0, f.name))}


def _in_sweep() -> bool:
    from hydra.core.hydra_config import HydraConfig
    from hydra.types import RunMode

    return HydraConfig.initialized() and HydraConfig.get().mode == RunMode.MULTIRUN


def _write_job_file(content: dict) -> None:
    """Write `content` as this job's file, in its Hydra folder, if this is a sweep's job."""
    from hydra.core.hydra_config import HydraConfig

    if _in_sweep():
        folder = Path(HydraConfig.get().runtime.output_dir)
        folder.mkdir(parents=True, exist_ok=True)
        (folder / JOB_FILE).write_text(json.dumps(content, ensure_ascii=False))


def _read_job_file(folder: Path) -> dict:
    """A job's file; {} where it left none (killed before its end)."""
    try:
        return json.loads((folder / JOB_FILE).read_text())
    except (OSError, ValueError):
        return {}


def _text(path: Path | None) -> str | None:
    """`path` as the table prints it: relative to the working directory where it lies below it."""
    if path is None:
        return None
    try:
        return str(path.relative_to(Path.cwd()))
    except ValueError:
        return str(path)
