"""Reddy's Table 2, from `lunarlander-cross.csv`: each copilot (at its arbitrator and α) × each pilot, success and crash.

The CSV is written by `experiments/reddy_tables.py` (docs/reddy.md); the section is
left out when it has no rows of training seed 0.
"""

from __future__ import annotations

from pathlib import Path

from blendbench.reports.lander import LanderBoard
from blendbench.reports.markdown import interval, table
from blendbench.reports.reddy_seeds import copilot_seed, cross_tables
from blendbench.reports.scope import pilot_order, rows_scope
from blendbench.reports.selection import labels
from blendbench.results.leaderboard import read_leaderboard
from blendbench.stats.pooling import group_conditions, pool

BOARD = "lunarlander-cross.csv"
METRICS = (("success_rate", "success rate"), ("crash_rate", "crash rate"))


def _arbitration(row: dict[str, str], label: str) -> str:
    """How a copilot was flown: `α 0.7` for plain qblend, else the condition's label."""
    return f"α {row['alpha']}" if row["arbitrator"] == "qblend" and row["alpha"] and not row["params"] else label


def lines(out_dir: Path) -> list[str]:
    """The section from `out_dir`'s CSV; [] when it has no rows of training seed 0."""
    rows_every_seed = read_leaderboard(out_dir / BOARD)
    rows = [r for r in rows_every_seed if copilot_seed(r) == 0]
    if not rows:
        return []
    groups = group_conditions(rows)
    cells = {(g[0]["copilot"], _arbitration(g[0], label), g[0]["pilot"]): {m: pool(g, m) for m, _ in METRICS}
             for label, g in zip(labels(list(groups)), groups.values())}
    copilots = sorted({(c, label) for c, label, _ in cells})
    pilots = sorted({p for _, _, p in cells}, key=pilot_order)
    text = [
        "",
        "## Reddy et al.'s copilots: cross-evaluation (Reddy's Table 2)",
        "",
        f"From [`{BOARD}`]({BOARD}), written by `experiments/reddy_tables.py` ([docs/reddy.md](../docs/reddy.md#tables)):",
        f"each Reddy copilot (rows, training seed 0, at the α it was trained with) with each pilot flying (columns), {rows_scope(rows)}.",
        "Bold: the copilot trained with that pilot. Each value is the mean and its 95% interval over the pooled",
        "episodes (Wilson's).",
    ]
    for metric, name in METRICS:
        body = []
        for copilot, label in copilots:
            row = [f"{copilot} ({label})"]
            for pilot in pilots:
                value = interval(cells[copilot, label, pilot][metric], metric) if (copilot, label, pilot) in cells else "—"
                row.append(f"**{value}**" if copilot == f"reddy_{pilot}" else value)
            body.append(row)
        text += ["", f"### {name}", ""] + table(["copilot \\ pilot"] + pilots, body)
    return text + cross_tables(rows_every_seed)


def present(out_dir: Path) -> bool:
    """Whether `out_dir` has this section (its CSV, with rows of training seed 0): the intro links the CSV then."""
    return any(copilot_seed(r) == 0 for r in read_leaderboard(out_dir / BOARD))


def section(lander: LanderBoard) -> list[str]:
    return lines(lander.out_dir)
