"""The discrete lander's board as its README sections read it: its records by pilot, their paper labels, the paired rows.

Built once by `read_lander` (which also writes `lunarlander-paired.csv`); every
section of `sections.LANDER_SECTIONS` is a function of it.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from blendbench.errors import BlendbenchError
from blendbench.reports.comparisons import BASELINES, paired_rows, write_paired
from blendbench.reports.scope import records_scope
from blendbench.reports.selection import PILOTS, Records, best_alpha, conditions_of, paper_labels, tested_labels
from blendbench.results.episode_store import store_path

PAIRED_BOARD = "lunarlander-paired.csv"


@dataclass(frozen=True)
class LanderBoard:
    """What the lander's sections are made from, read and computed once a render."""

    out_dir: Path
    board: Path  # `<out_dir>/lunarlander.csv`
    records: Records  # every per-episode record of the board
    by_pilot: dict[str, dict[str, Records]]  # pilot -> label -> records: the paper copilot, training seed 0
    episodes: str  # episodes per condition and seed, as text
    seeds: str  # the evaluation seeds, as text
    labels_of: dict[str, list[str]]  # pilot -> the paper's conditions (its qblend at its best α)
    tested: dict[str, list[str]]  # pilot -> the conditions its paired tests cover
    paired: list[dict]  # the paired CSV's rows
    baselines: tuple[str, ...]  # the conditions every other is compared with (default: bl, ai)

    @property
    def pilots(self) -> list[str]:
        return list(self.by_pilot)


def read_lander(board: Path, records: Records, baselines: tuple[str, ...] = BASELINES) -> LanderBoard:
    """The lander's board from its `records`, and its paired CSV (each condition against `baselines`) written beside it."""
    by_pilot = {p: conditions for p in PILOTS if (conditions := conditions_of(records, p))}
    if not by_pilot:
        raise BlendbenchError(f"{store_path(board)} has no per-episode records of the paper copilot: run blendbench-publish without --render-only")
    episodes, seeds = records_scope([r for conditions in by_pilot.values() for g in conditions.values() for r in g])
    labels_of = {p: paper_labels(best_alpha(by_pilot[p])) for p in by_pilot}
    tested = {p: tested_labels(by_pilot[p], labels_of[p]) for p in by_pilot}
    rows = [row for p in by_pilot for row in paired_rows(p, by_pilot[p], tested[p], baselines=baselines)]
    write_paired(board.parent / PAIRED_BOARD, rows)
    return LanderBoard(board.parent, board, records, by_pilot, episodes, seeds, labels_of, tested, rows, baselines)
