"""The paired table: every condition against the baselines (the pilot alone, BL, and the copilot alone, AI, unless
`blendbench-compare --baseline` names others), a cell a comparison.

A cell is a paired CSV row as `comparisons.paired_rows` gives it (from `stats/paired`):
the difference, its interval at Holm's level, p after Holm and the verdict. Shown for every
task but the lander, and for the lander's pilots that the H1 table (`h1.py`) leaves out.
"""

from __future__ import annotations

from collections.abc import Sequence

from blendbench.reports import h1
from blendbench.reports.comparisons import BASELINES
from blendbench.reports.lander import PAIRED_BOARD, LanderBoard
from blendbench.reports.markdown import paired_cell, table

_SHOWN = {"reward": "reward", "success": "success", "on_pad": "on pad"}
_NAMES = {"bl": "BL", "ai": "AI"}


def _against(baselines: Sequence[str]) -> str:
    """What the conditions are compared with, in words."""
    if tuple(baselines) == BASELINES:
        return "the pilot alone (BL) and the copilot alone (AI)"
    return " and ".join(f"`{b}`" for b in baselines)


def paired_table(rows: Sequence[dict], pilots: Sequence[str], paired_name: str, with_pad: bool,
                 baselines: Sequence[str] = BASELINES) -> list[str]:
    """The section: each pilot's conditions against `baselines` on reward and success (and on pad where there is a pad)."""
    metrics = ("reward", "success") + (("on_pad",) if with_pad else ())
    at = {(r["pilot"], r["condition"], r["baseline"], r["metric"]): r for r in rows}
    body = []
    for pilot in pilots:
        for condition in dict.fromkeys(r["condition"] for r in rows if r["pilot"] == pilot):
            cells = [at.get((pilot, condition, b, m)) for m in metrics for b in baselines]
            body.append([pilot, condition] + [paired_cell(c) if c else "—" for c in cells])
    if not body:
        return []
    header = ["pilot", "condition"] + [f"{_SHOWN[m]} vs {_NAMES.get(b, b)}" for m in metrics for b in baselines]
    return [
        "",
        "## Paired comparisons",
        "",
        f"Each condition against {_against(baselines)} over the same episode seeds: the paired",
        "difference (condition − baseline), its interval at Holm's level and its p-value after Holm's correction within the",
        f"pilot × metric family, as in the lander's H1 table. [`{paired_name}`]({paired_name}) has every comparison (also the crash rate).",
        "",
    ] + table(header, body)


def section(lander: LanderBoard) -> list[str]:
    """The lander's pilots that the H1 table leaves out (a researcher's own conditions, other baselines, no A0.5 or A0.7
    beside both BL and AI)."""
    shown = h1.pilots_shown(lander)
    others = [p for p in lander.pilots if p not in shown]
    return paired_table([r for r in lander.paired if r["pilot"] in others], others, PAIRED_BOARD, with_pad=True, baselines=lander.baselines)
