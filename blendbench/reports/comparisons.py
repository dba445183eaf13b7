"""`lunarlander-paired.csv` and the README's H1 table: each of the paper's conditions against both baselines, paired.

For every pilot (the shipped copilot, all seeds' episodes pooled), each of the
paper's conditions (`selection.paper_labels`; a pilot flown without the paper's Aβ
conditions, as in a researcher's own sweep: every condition it holds, `selection.tested_labels`)
is compared with the pilot alone (`bl`) and with the copilot alone (`ai`), and `ai` with `bl`, on reward,
success, on-pad and crash rates (`paired.py`). Holm's correction runs within
each pilot × metric family: all of that pilot's comparisons on that metric.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Mapping, Sequence
from pathlib import Path

from blendbench.files import atomic_write
from blendbench.stats.paired import METRICS, judge, pair_up, paired_rate, paired_reward
from blendbench.reports.selection import Records

COLUMNS = ("pilot", "condition", "baseline", "metric", "difference", "ci_low", "ci_high", "ci_level", "p_value", "p_holm", "verdict",
           "test", "pairs", "p_wilcoxon", "p_mcnemar")
H1_BETAS = (0.5, 0.7)


def _tests(conditions: Mapping[str, Records], labels: Sequence[str]) -> list[tuple[str, str]]:
    """(condition, baseline) pairs: every paper condition but the baselines against bl and ai, then ai against bl."""
    pairs = [(c, b) for c in labels if c not in ("bl", "ai") for b in ("bl", "ai")] + [("ai", "bl")]
    return [(c, b) for c, b in pairs if c in conditions and b in conditions]


def paired_rows(pilot: str, conditions: Mapping[str, Records], labels: Sequence[str], resamples: int = 10_000) -> list[dict]:
    """The paired CSV's rows for one pilot, Holm-corrected within each metric."""
    rows = []
    for name, metric, is_rate, higher_is_better in METRICS:
        family = []
        for condition, baseline in _tests(conditions, labels):
            x, y = pair_up(conditions[condition], conditions[baseline], metric)
            family.append((condition, baseline, paired_rate(x, y) if is_rate else paired_reward(x, y, 0, resamples)))
        for (condition, baseline, _), j in zip(family, judge([t for _, _, t in family], higher_is_better)):
            rows.append({"pilot": pilot, "condition": condition, "baseline": baseline, "metric": name,
                         "difference": j.test.difference, "ci_low": j.ci_low, "ci_high": j.ci_high, "ci_level": 1 - j.alpha,
                         "p_value": j.test.p_value, "p_holm": j.p_holm, "verdict": j.verdict, "test": j.test.test,
                         "pairs": j.test.pairs, "p_wilcoxon": "", "p_mcnemar": "", j.test.other_p[0]: j.test.other_p[1]})
    return rows


def write_paired(path: Path, rows: Sequence[dict]) -> Path:
    """Write the paired CSV atomically (numbers to 6 significant digits)."""
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=COLUMNS, lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: f"{v:.6g}" if isinstance(v, float) else v for k, v in row.items()})
    atomic_write(path, lambda f: f.write(out.getvalue()), mode="w")
    return path


def _cell(row: Mapping, digits: int) -> str:
    mark = {"better": "**better**", "worse": "worse", "no difference": "n.s."}[row["verdict"]]
    return (f"{row['difference']:+.{digits}f} [{row['ci_low']:+.{digits}f}, {row['ci_high']:+.{digits}f}], "
            f"p<sub>Holm</sub> {row['p_holm']:.2g}: {mark}")


def h1_section(rows: Sequence[dict], pilots: Sequence[str], paired_name: str) -> list[str]:
    """The paper's H1 for every pilot: is each of A0.5 and A0.7 better than both baselines in reward and on-pad rate?"""
    at = {(r["pilot"], r["condition"], r["baseline"], r["metric"]): r for r in rows}
    text = [
        "",
        "## The paper's H1, tested paired",
        "",
        "H1 (Singh & Heard 2023): Aβ at β 0.5 and 0.7 beats both the pilot alone (BL) and the copilot alone (AI) in reward",
        "and in land-on-pad rate. Each cell is the paired difference (condition − baseline) over the same episode seeds,",
        "its interval at Holm's level for that test within the pilot × metric family (95% before the correction; reward:",
        "paired bootstrap; on pad: Newcombe's paired score interval) and its p-value after Holm's correction (reward: sign-flip",
        "permutation test of the mean; on pad: the test Newcombe's interval inverts; the CSV has Wilcoxon's and McNemar's",
        "p beside). A verdict needs both p<sub>Holm</sub> below 0.05 and the interval on that side of 0 (`stats/paired.py`).",
        f"H1 holds for a β only if all four are **better** at 0.05. From [`{paired_name}`]({paired_name}), which has",
        "every comparison (also hoai, A0.3, qblend, success and crash).",
        "",
    ]
    header = ["pilot", "β", "reward vs BL", "reward vs AI", "on pad vs BL", "on pad vs AI", "H1"]
    body = []
    for pilot in pilots:
        for beta in H1_BETAS:
            cells = [at.get((pilot, f"abeta beta={beta:g}", b, m)) for m in ("reward", "on_pad") for b in ("bl", "ai")]
            if None in cells:
                continue
            holds = all(c["verdict"] == "better" for c in cells)
            body.append([pilot, f"{beta:g}"] + [_cell(c, 1 if c["metric"] == "reward" else 2) for c in cells] + ["**holds**" if holds else "does not hold"])
    if not body:
        return []
    return text + ["| " + " | ".join(header) + " |", "|---" * len(header) + "|"] + ["| " + " | ".join(r) + " |" for r in body]


_SHOWN = {"reward": "reward", "success": "success", "on_pad": "on pad"}


def task_paired_section(rows: Sequence[dict], pilots: Sequence[str], paired_name: str, with_pad: bool) -> list[str]:
    """A task's paired table: every condition against the pilot alone (BL) and the copilot alone (AI), on reward and
    success (and the on-pad rate on a task with a pad), as the H1 table's cells."""
    metrics = ("reward", "success") + (("on_pad",) if with_pad else ())
    at = {(r["pilot"], r["condition"], r["baseline"], r["metric"]): r for r in rows}
    body = []
    for pilot in pilots:
        for condition in dict.fromkeys(r["condition"] for r in rows if r["pilot"] == pilot):
            cells = [at.get((pilot, condition, b, m)) for m in metrics for b in ("bl", "ai")]
            body.append([pilot, condition] + [_cell(c, 1 if c["metric"] == "reward" else 2) if c else "—" for c in cells])
    if not body:
        return []
    header = ["pilot", "condition"] + [f"{_SHOWN[m]} vs {b.upper()}" for m in metrics for b in ("bl", "ai")]
    return [
        "",
        "## Paired comparisons",
        "",
        "Each condition against the pilot alone (BL) and the copilot alone (AI) over the same episode seeds: the paired",
        "difference (condition − baseline), its interval at Holm's level and its p-value after Holm's correction within the",
        f"pilot × metric family, as in the lander's H1 table. [`{paired_name}`]({paired_name}) has every comparison (also the crash rate).",
        "",
        "| " + " | ".join(header) + " |",
        "|---" * len(header) + "|",
    ] + ["| " + " | ".join(r) + " |" for r in body]
