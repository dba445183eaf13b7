"""The paired table: every condition against the pilot alone (BL) and the copilot alone (AI), a cell a comparison.

A cell is a paired CSV row as `comparisons.paired_rows` gives it (from `stats/paired`):
the difference, its 95% interval, p after Holm and the verdict. Shown for every
task but the lander, and for the lander's pilots flown without the paper's conditions
(a researcher's own sweep); the lander's paper conditions get the H1 table (`h1.py`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from blendbench.reports.lander import PAIRED_BOARD, LanderBoard
from blendbench.reports.markdown import table

_SHOWN = {"reward": "reward", "success": "success", "on_pad": "on pad"}
_MARKS = {"better": "**better**", "worse": "worse", "no difference": "n.s."}


def cell(row: Mapping) -> str:
    """`+12.3 [+4.0, +20.1], p<sub>Holm</sub> 0.003: **better**`: one paired comparison."""
    digits = 1 if row["metric"] == "reward" else 2
    return (f"{row['difference']:+.{digits}f} [{row['ci_low']:+.{digits}f}, {row['ci_high']:+.{digits}f}], "
            f"p<sub>Holm</sub> {row['p_holm']:.2g}: {_MARKS[row['verdict']]}")


def paired_table(rows: Sequence[dict], pilots: Sequence[str], paired_name: str, with_pad: bool) -> list[str]:
    """The section: each pilot's conditions against BL and AI on reward and success (and on pad where there is a pad)."""
    metrics = ("reward", "success") + (("on_pad",) if with_pad else ())
    at = {(r["pilot"], r["condition"], r["baseline"], r["metric"]): r for r in rows}
    body = []
    for pilot in pilots:
        for condition in dict.fromkeys(r["condition"] for r in rows if r["pilot"] == pilot):
            cells = [at.get((pilot, condition, b, m)) for m in metrics for b in ("bl", "ai")]
            body.append([pilot, condition] + [cell(c) if c else "—" for c in cells])
    if not body:
        return []
    header = ["pilot", "condition"] + [f"{_SHOWN[m]} vs {b.upper()}" for m in metrics for b in ("bl", "ai")]
    return [
        "",
        "## Paired comparisons",
        "",
        "Each condition against the pilot alone (BL) and the copilot alone (AI) over the same episode seeds: the paired",
        "difference (condition − baseline), its 95% interval and its p-value after Holm's correction within the pilot ×",
        f"metric family, as in the lander's H1 table. [`{paired_name}`]({paired_name}) has every comparison (also the crash rate).",
        "",
    ] + table(header, body)


def section(lander: LanderBoard) -> list[str]:
    """The lander's pilots whose tests are not the paper's (a researcher's own conditions)."""
    others = [p for p in lander.pilots if lander.tested[p] != lander.labels_of[p]]
    return paired_table([r for r in lander.paired if r["pilot"] in others], others, PAIRED_BOARD, with_pad=True)
