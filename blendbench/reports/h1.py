"""The README's H1 table: is each of A0.5 and A0.7 better than both baselines in reward and on-pad rate, paired?"""

from __future__ import annotations

from blendbench.reports.lander import PAIRED_BOARD, LanderBoard
from blendbench.reports.comparisons import BASELINES
from blendbench.reports.markdown import paired_cell, table

H1_BETAS = (0.5, 0.7)
_TESTS = [(m, b) for m in ("reward", "on_pad") for b in ("bl", "ai")]


def _body(lander: LanderBoard) -> list[list[str]]:
    """A row a pilot and β whose four comparisons are in the paired rows (none unless the baselines are BL and AI)."""
    if lander.baselines != BASELINES:
        return []
    at = {(r["pilot"], r["condition"], r["baseline"], r["metric"]): r for r in lander.paired}
    body = []
    for pilot in lander.pilots:
        for beta in H1_BETAS:
            cells = [at.get((pilot, f"abeta beta={beta:g}", b, m)) for m, b in _TESTS]
            if None in cells:
                continue
            holds = all(c["verdict"] == "better" for c in cells)
            body.append([pilot, f"{beta:g}"] + [paired_cell(c) for c in cells] + ["**holds**" if holds else "does not hold"])
    return body


def pilots_shown(lander: LanderBoard) -> set[str]:
    """The pilots with a row in the H1 table (the paired table shows the others)."""
    return {row[0] for row in _body(lander)}


def section(lander: LanderBoard) -> list[str]:
    """The H1 table; [] when no pilot has a row."""
    body = _body(lander)
    if not body:
        return []
    return [
        "",
        "## The paper's H1, tested paired",
        "",
        "The paper's H1 (Singh & Heard 2023) is that Aβ at β 0.5 and 0.7 beats both the pilot alone (BL) and the copilot alone (AI) in reward",
        "and in land-on-pad rate. Each cell is the paired difference (condition − baseline) over the same episode seeds,",
        "its interval at Holm's level for that test within the pilot × metric family (95% before the correction; reward:",
        "paired bootstrap; on pad: Newcombe's paired score interval) and its p-value after Holm's correction (reward: sign-flip",
        "permutation test of the mean; on pad: the test Newcombe's interval inverts; the CSV has Wilcoxon's and McNemar's",
        "p beside). A verdict needs both p<sub>Holm</sub> below 0.05 and the interval on that side of 0 (`stats/paired.py`).",
        f"H1 holds for a β only if all four verdicts are \"better\" at 0.05. From [`{PAIRED_BOARD}`]({PAIRED_BOARD}), which has",
        "every comparison (also hoai, A0.3, qblend, success and crash).",
        "",
    ] + table(["pilot", "β", "reward vs BL", "reward vs AI", "on pad vs BL", "on pad vs AI", "H1"], body)
