"""The README's cells and tables: one markdown-table writer, a mean with its interval, a spread across seeds.

Every table of the generated README goes through `table`, every paired comparison through `paired_cell`; every "mean ± sd across
seeds" cell through `spread` (or `mean_sd` where only the two numbers are shown).
Rewards are written to 0.1, rates to 0.01 (`digits`). A sentence that states a paired verdict links its row with `claim_link`
(the convention in docs/results.md's opening; `tests/test_claims.py` checks every such link).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from blendbench.stats.pooling import Pooled

_MARKS = {"better": "**better**", "worse": "worse", "no difference": "n.s."}  # a paired verdict as a cell shows it


def table(header: Sequence[str], body: Sequence[Sequence[str]]) -> list[str]:
    """A markdown table's lines: the header, the `|---|` rule, a line a row."""
    return ["| " + " | ".join(header) + " |", "|---" * len(header) + "|"] + ["| " + " | ".join(cells) + " |" for cells in body]


def digits(metric: str) -> int:
    """Decimals a metric is shown with: 1 for reward, 2 for rates."""
    return 1 if metric == "reward" else 2


def interval(p: Pooled, metric: str) -> str:
    """`152.3 [140.1, 163.0]`: the mean and its 95% interval."""
    d = digits(metric)
    return f"{p.mean:.{d}f} [{p.ci_low:.{d}f}, {p.ci_high:.{d}f}]"


def mean_sd(values: Sequence[float]) -> tuple[float, float]:
    """The mean and the standard deviation (n - 1; 0 for one value) of per-seed scores."""
    return float(np.mean(values)), float(np.std(values, ddof=1)) if len(values) > 1 else 0.0


def spread(values: Sequence[float], metric: str) -> str:
    """`0.56 ± 0.05 (0.49 to 0.63)`: the mean and standard deviation across seeds, and their range."""
    d = digits(metric)
    mean, sd = mean_sd(values)
    return f"{mean:.{d}f} ± {sd:.{d}f} ({min(values):.{d}f} to {max(values):.{d}f})"


def paired_cell(row: Mapping) -> str:
    """`+12.3 [+4.0, +20.1], p<sub>Holm</sub> 0.003: **better**`: one paired comparison."""
    d = digits(row["metric"])
    return (f"{row['difference']:+.{d}f} [{row['ci_low']:+.{d}f}, {row['ci_high']:+.{d}f}], "
            f"p<sub>Holm</sub> {row['p_holm']:.2g}: {_MARKS[row['verdict']]}")


def claim_link(board: str, row: Mapping) -> str:
    """`[+0.25, better](board#laggy/abeta+beta=0.5/ai/on_pad)`: a paired row's difference and verdict, linked to the row
    (its pilot, condition, baseline and metric, each with its spaces written `+`)."""
    key = "/".join(str(row[k]).replace(" ", "+") for k in ("pilot", "condition", "baseline", "metric"))
    return f"[{row['difference']:+.{digits(row['metric'])}f}, {row['verdict']}]({board}#{key})"
