"""`blendbench-compare DIR`: the paired comparisons of every condition in a folder of records, printed and as report.html.

The same render as `blendbench-publish --out DIR --render-only` (`sections.readme_lines`:
every board's tables, paired comparisons with Holm's correction within pilot × metric,
and plots; the paired CSVs and plots are written into DIR as that render writes them),
each condition against the pilot alone and the copilot alone, or against the
conditions named as baselines. The paired sections are printed; the whole report
goes to `DIR/report.html` (`html.page`). README.md is left as it was.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from blendbench.errors import BlendbenchError
from blendbench.files import atomic_write
from blendbench.reports.comparisons import BASELINES
from blendbench.reports.html import page
from blendbench.reports.other_tasks import task_boards
from blendbench.reports.sections import readme_lines
from blendbench.reports.selection import conditions_of
from blendbench.results.episode_store import read_store, store_path

REPORT = "report.html"
PAIRED_TITLES = ("## Paired comparisons", "## The paper's H1, tested paired")


def labels_in(out_dir: Path) -> set[str]:
    """Every condition's label in the folder's boards (each pilot and copilot's table, as the render labels them)."""
    found: set[str] = set()
    for board in task_boards(out_dir):
        records = read_store(store_path(board))
        for pilot, copilot in sorted({(r["pilot"], r["copilot"]) for r in records}):
            found |= set(conditions_of(records, pilot, copilot))
    return found


def _check(out_dir: Path, baselines: Sequence[str]) -> None:
    if not out_dir.is_dir():
        raise BlendbenchError(f"{out_dir} is not a folder: give the folder of a sweep's boards (blendbench leaderboard.path=DIR/lunarlander.csv)")
    if not task_boards(out_dir):
        raise BlendbenchError(f"{out_dir} has no task board with per-episode records (<task>.csv beside <task>-episodes/*.parquet)")
    if tuple(baselines) != BASELINES:
        labels = labels_in(out_dir)
        if missing := [b for b in baselines if b not in labels]:
            raise BlendbenchError(f"--baseline {missing[0]!r}: no condition in {out_dir} has that label; its labels: {', '.join(sorted(labels))}")


def paired_sections(lines: Sequence[str]) -> list[str]:
    """The paired sections of the README's lines: from each paired heading to the next heading of its level or above."""
    out, inside = [], False
    for line in lines:
        if line.startswith("#") and not line.startswith("###"):
            inside = line.startswith(PAIRED_TITLES)
        if inside:
            out.append(line)
    return out


def compare(out_dir: Path, baselines: Sequence[str] = BASELINES) -> tuple[list[str], Path]:
    """The paired sections (to print) and the report written into `out_dir`."""
    _check(out_dir, baselines)
    lines = readme_lines(out_dir, tuple(baselines))
    report = out_dir / REPORT
    html = page(lines, out_dir, f"blendbench-compare {out_dir}")
    atomic_write(report, lambda file: file.write(html), mode="w")
    return paired_sections(lines), report
