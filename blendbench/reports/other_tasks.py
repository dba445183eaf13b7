"""Every other task's part of the README: its paired table and a table a pilot, from its own board's records.

A task's board is `<task>.csv` with its records in `<task>-episodes/`; its
conditions are those flown with the copilot most of its records flew (the task's
own, training seed 0), and its paired CSV `<task>-paired.csv` is written beside it;
where that copilot's other training seeds flew too, `<task>-paired-copilots.csv`
and its table (`h1_copilots`) as well.
"""

from __future__ import annotations

from pathlib import Path

from blendbench.reports.comparisons import BASELINES, paired_rows, write_paired
from blendbench.reports.h1_copilots import copilots_lines
from blendbench.reports.paired_table import paired_table
from blendbench.reports.pilot_tables import pilot_tables
from blendbench.reports.scope import pilot_order, records_scope
from blendbench.reports.selection import Records, conditions_of
from blendbench.results.episode_store import read_store, store_path
from blendbench.tasks import TASKS, get_task


def task_boards(out_dir: Path) -> list[Path]:
    """The task boards in `out_dir` with per-episode records (`<task>-episodes/`), in `tasks.TASKS` order."""
    boards = [out_dir / f"{name}.csv" for name in TASKS]
    return [b for b in boards if any(store_path(b).glob("*.parquet"))]


def _main_copilot(records: Records) -> str:
    """The copilot most of a board's records flew with (the task's own; ties: the first by name)."""
    counts: dict[str, int] = {}
    for record in records:
        counts[record["copilot"]] = counts.get(record["copilot"], 0) + 1
    return min(counts, key=lambda name: (-counts[name], name))


def task_section(board: Path, baselines: tuple[str, ...] = BASELINES) -> list[str]:
    """The task's part of README.md, from `board`'s records; writes `<task>-paired.csv` (against `baselines`) beside it."""
    task, records, out_dir = get_task(board.stem), read_store(store_path(board)), board.parent
    copilot = _main_copilot(records)
    every_pilot = sorted({r["pilot"] for r in records}, key=pilot_order)
    conditions = {p: chosen for p in every_pilot if (chosen := conditions_of(records, p, copilot))}
    pilots = list(conditions)
    episodes, seeds = records_scope([r for g in conditions.values() for c in g.values() for r in c])
    paired = f"{task.name}-paired.csv"
    rows = [row for p in pilots for row in paired_rows(p, conditions[p], list(conditions[p]), baselines=baselines)]
    write_paired(out_dir / paired, rows)
    store = store_path(board).name
    text = [
        "",
        f"# {task.name}",
        "",
        f"`env={task.name}` ({task.action_space} actions, the goal: {task.goal_description}), from"
        f" [`{board.name}`]({board.name}) and [`{paired}`]({paired}); per-episode records in [`{store}/`]({store}).",
        f"The {copilot} copilot, {episodes} episodes for each of the seeds {seeds}. Each value is the mean over a condition's episodes",
        "and its 95% interval (Wilson's for rates, the percentile bootstrap of the pooled episodes for reward).",
    ]
    text += paired_table(rows, pilots, paired, with_pad="pad_rate" in task.metrics, baselines=baselines)
    text += copilots_lines(records, pilots, copilot, out_dir, task.name, "## H1 over the copilot training runs")
    text += ["", "## By pilot"]
    return text + pilot_tables(conditions, out_dir, f"{task.name}, copilot={copilot}, {episodes} episodes × seeds {seeds}", task, "###")
