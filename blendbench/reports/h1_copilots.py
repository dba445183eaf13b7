"""The README's H1 over the copilot training runs: `<task>-paired-copilots.csv` and its table, beside the seed-0 H1 table.

Every pilot flown by at least two training seeds of the task's copilot gets its rows (`paired_copilots.pilot_rows`);
the table shows, a pilot and β, the four comparisons of H1 (A0.5 and A0.7 against BL and AI, in reward and on the
pad) over the copilots: the random-effects difference, its interval at Holm's level, p<sub>Holm</sub>, the
heterogeneity (τ, I²) and the verdict. The pilots flown by one copilot only are named in a sentence.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

from blendbench.reports.h1 import H1_BETAS
from blendbench.reports.lander import LanderBoard
from blendbench.reports.markdown import digits, paired_cell, table
from blendbench.reports.comparisons import write_paired
from blendbench.reports.paired_copilots import COLUMNS, pilot_rows
from blendbench.reports.selection import Records

_TESTS = [(m, b) for m in ("reward", "on_pad") for b in ("bl", "ai")]


def csv_name(task: str) -> str:
    return f"{task}-paired-copilots.csv"


def cell(row: Mapping) -> str:
    """A paired cell (`markdown.paired_cell`) and its heterogeneity: `+28.2 [−86.0, +142.4], p<sub>Holm</sub> 1: n.s. (τ 64.8, I² 0.95)`."""
    return f"{paired_cell(row)} (τ {row['tau']:.{digits(row['metric'])}f}, I² {row['i2']:.2f})"


def h1_body(rows: Sequence[Mapping]) -> list[list[str]]:
    """A table row a pilot and β with all four H1 comparisons in `rows`, the last cell whether H1 holds over the copilots."""
    at = {(r["pilot"], r["condition"], r["baseline"], r["metric"]): r for r in rows}
    body = []
    for pilot in dict.fromkeys(r["pilot"] for r in rows):
        for beta in H1_BETAS:
            cells = [at.get((pilot, f"abeta beta={beta:g}", b, m)) for m, b in _TESTS]
            if None not in cells:
                holds = all(c["verdict"] == "better" for c in cells)
                body.append([pilot, f"{beta:g}"] + [cell(c) for c in cells] + ["**holds**" if holds else "does not hold"])
    return body


def holds_sentence(body: Sequence[Sequence[str]]) -> str:
    """The README's statement of H1 from the table: where it holds over the copilots, or that it holds nowhere."""
    holding = [f"{row[0]} at β {row[1]}" for row in body if row[-1] == "**holds**"]
    if not holding:
        return "**Over the copilot training runs, H1 holds for no pilot at either β.**"
    return f"**Over the copilot training runs, H1 holds for {', '.join(holding)} only.**"


def copilots_lines(records: Records, pilots: Sequence[str], copilot: str, out_dir: Path, task: str, heading: str) -> list[str]:
    """The section for `task`'s board: writes `<task>-paired-copilots.csv` into `out_dir`; [] when no pilot has two copilots."""
    of_pilot = {p: pilot_rows(records, p, copilot) for p in pilots}
    rows = [row for p in pilots for row in of_pilot[p]]
    if not rows:
        return []
    name = csv_name(task)
    write_paired(out_dir / name, rows, COLUMNS)
    body = h1_body(rows)
    alone = [p for p in pilots if not of_pilot[p]]
    copilots = max(r["copilots"] for r in rows)
    text = [
        "", heading, "",
        f"The paired tables rest on one copilot (training seed 0). Here each comparison is made over the {copilots} copilot",
        f"training runs of `{copilot}` that flew it, the run as the unit and its episodes nested in it (`stats/over_copilots.py`):",
        "the random-effects difference over the copilots (DerSimonian-Laird), its interval at Holm's level within the",
        "pilot × metric family (Hartung-Knapp, 95% before the correction) and p<sub>Holm</sub> of the test it inverts; the",
        "verdict is read from that interval. In brackets the heterogeneity: τ, the spread of the true differences between",
        "copilots, and I², the share of the spread of the per-copilot differences beyond the episodes' noise. The stratified",
        "test over the episodes (CMH for rates, a stratified sign-flip for reward), Cochran's Q p (`heterogeneity`) and every",
        f"other comparison (hoai, A0.3, qblend, success, crash) are in [`{name}`]({name}).",
    ]
    if alone:
        text += ["", f"Left out: {', '.join(alone)}, flown by one copilot only (training seed 0), which gives no spread between copilots."]
    if not body:
        return text
    return text + ["", holds_sentence(body), ""] + table(["pilot", "β", "reward vs BL", "reward vs AI", "on pad vs BL", "on pad vs AI", "H1"], body)


def section(lander: LanderBoard) -> list[str]:
    """The discrete lander's H1 over the paper copilot's training runs (`lunarlander-paired-copilots.csv`)."""
    return copilots_lines(lander.records, lander.pilots, "paper", lander.out_dir, lander.board.stem,
                          "## The paper's H1 over the copilot training runs")
