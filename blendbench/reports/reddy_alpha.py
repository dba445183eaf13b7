"""Reddy's Table 1 style, from `lunarlander-qblend.csv`: per pilot and copilot, every α's metrics, the best α marked.

The CSV and its plot are written by `experiments/reddy_tables.py` (docs/reddy.md);
the section is left out when the CSV has no qblend rows of training seed 0.
"""

from __future__ import annotations

from pathlib import Path

from blendbench.reports.lander import LanderBoard
from blendbench.reports.markdown import interval, table
from blendbench.reports.reddy_seeds import copilot_seed, sweep_tables
from blendbench.reports.scope import pilot_order, rows_scope
from blendbench.results.leaderboard import read_leaderboard
from blendbench.stats.pooling import Pooled, group_conditions, pool

BOARD, PLOT = "lunarlander-qblend.csv", "lunarlander-qblend.png"
METRICS = (("reward", "reward"), ("success_rate", "success"), ("pad_rate", "on pad"), ("crash_rate", "crash"))
Sweeps = dict[tuple[str, str], dict[float, dict[str, Pooled]]]  # (pilot, copilot) -> α -> metric -> pooled


def every_seed(out_dir: Path) -> list[dict[str, str]]:
    """The CSV's qblend rows with an α, every copilot training seed."""
    return [r for r in read_leaderboard(out_dir / BOARD) if r["arbitrator"] == "qblend" and r["alpha"]]


def _sweeps(rows: list[dict[str, str]]) -> Sweeps:
    sweeps: Sweeps = {}
    for group in group_conditions(rows).values():
        row = group[0]
        sweeps.setdefault((row["pilot"], row["copilot"]), {})[float(row["alpha"])] = {m: pool(group, m) for m, _ in METRICS}
    return dict(sorted(sweeps.items(), key=lambda kv: (pilot_order(kv[0][0]), kv[0][1])))


def lines(out_dir: Path) -> list[str]:
    """The section from `out_dir`'s CSV; [] when it has no rows of training seed 0."""
    rows_every_seed = every_seed(out_dir)
    rows = [r for r in rows_every_seed if copilot_seed(r) == 0]
    if not rows:
        return []
    sweeps = _sweeps(rows)
    best = {key: max(at, key=lambda alpha: at[alpha]["reward"].mean) for key, at in sweeps.items()}
    text = [
        "",
        "## Reddy et al.'s copilots: the α sweep (qblend)",
        "",
        f"From [`{BOARD}`]({BOARD}), written by `experiments/reddy_tables.py` ([docs/reddy.md](../docs/reddy.md#tables)):",
        f"each pilot with its own Reddy copilot (training seed 0, the shipped one) under `qblend` at each α (α = 1: the pilot",
        f"alone), {rows_scope(rows)}.",
        "The best α of a pilot is the one with the best mean reward (Reddy's rule). Each value is the mean and its",
        "95% interval over the pooled episodes (rates: Wilson's; reward: the normal approximation).",
        "",
    ]
    if (out_dir / PLOT).exists():
        text += [f"![reward, success, on-pad and crash rates against α]({PLOT})", ""]
    summary = [[*key, f"{best[key]:g}"] + [interval(at[best[key]][m], m) for m, _ in METRICS]
               + [interval(at[1.0]["reward"], "reward") if 1.0 in at else "—"] for key, at in sweeps.items()]
    header = ["pilot", "copilot", "best α"] + [f"{name} at best α" if m == "reward" else name for m, name in METRICS]
    text += table(header + ["reward at α = 1 (the pilot alone)"], summary)
    for key, at in sweeps.items():
        body = [[f"**{alpha:g}** (best)" if alpha == best[key] else f"{alpha:g}"] + [interval(at[alpha][m], m) for m, _ in METRICS]
                for alpha in sorted(at)]
        text += ["", f"### pilot = {key[0]}, copilot = {key[1]}", ""] + table(["α"] + [name for _, name in METRICS], body)
    return text + sweep_tables(rows_every_seed, METRICS)


def present(out_dir: Path) -> bool:
    """Whether `out_dir` has this section (its CSV, with rows of training seed 0): the intro links the CSV then."""
    return any(copilot_seed(r) == 0 for r in every_seed(out_dir))


def section(lander: LanderBoard) -> list[str]:
    return lines(lander.out_dir)
