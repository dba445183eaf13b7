"""The analysis as one markdown page: who the data came from, Tables I-III, the tests, the figures."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pandas as pd

from blendbench.study.analysis import MIN_GROUP, TABLE1
from blendbench.study.study_data import StudyData
from blendbench.study.answers import MODEL
from blendbench.study.tlx import TITLES as TLX_TITLES

TITLES = {
    "table1": "Table I: performance and workload per condition",
    "table2": "Table II: NASA-TLX ratings relative to BL1",
    "table3": "Table III: physiology per condition",
}


def markdown_report(data: StudyData, values: pd.DataFrame, tables: Mapping[str, pd.DataFrame], tests: Mapping[str, pd.DataFrame],
                    figures: list[Path], last_n: int, workload: str) -> str:
    participants = sorted(values.participant.unique())
    episodes = data.episodes.groupby(["participant", "condition"]).episode.count()
    lines = ["# blendbench study analysis", ""]
    simulated = sorted(values[values.human & (values.source != "human")].participant.unique())
    if simulated:
        lines += [f"> **Simulated data.** The pilots of {', '.join(simulated)} were simulated, not people: these numbers describe no one.", ""]
    modelled = sorted(data.trials[data.trials.tlx_by == "model"].participant.unique())
    if modelled:
        lines += [f"> **Modelled workload.** The NASA-TLX answers of {', '.join(modelled)} came from blendbench's seeded answer "
                  f"model ({MODEL}), not from a person.", ""]
    lines += [
        f"{len(participants)} participant(s): {', '.join(participants)}. Episodes per trial: {episodes.min()} to {episodes.max()}; "
        f"Table I averages the last {last_n} of each trial (fewer where a trial has fewer). Workload: {workload} NASA-TLX. "
        "Each cell: mean (sd) across participants.",
        "",
    ]
    labels = {"table1": TABLE1, "table2": TLX_TITLES}
    arbitrators = dict(zip(values.condition, values.arbitrator))
    for name, table in tables.items():
        lines += [f"## {TITLES[name]}", ""]
        lines += _table(table, labels.get(name, {}), arbitrators) if not table.empty else ["(not measured)"]
        lines.append("")
    lines += ["## Kruskal-Wallis across the conditions a person flew", ""] + _too_few(tests["kruskal"])
    lines += _plain(tests["kruskal"], {"measure": "{}", "H": "{:.4f}", "df": "{}", "p": "{:.4g}", "groups": "{}", "n": "{}", "smallest": "{}"})
    lines += ["", "## Spearman correlations over (participant, condition)", ""]
    if len(participants) == 1:
        lines += [f"> **One participant.** These correlations are {participants[0]}'s conditions, not a population's.", ""]
    lines += _plain(tests["spearman"], {"x": "{}", "y": "{}", "rho": "{:.4f}", "p": "{:.4g}", "n": "{}"})
    lines += ["", "## Figures", ""] + [f"![{f.stem}]({f.name})" for f in figures]
    return "\n".join(lines) + "\n"


def _too_few(kruskal: pd.DataFrame) -> list[str]:
    """A warning where a test had fewer than MIN_GROUP participants in some condition, else nothing."""
    if kruskal.empty or kruskal.smallest.min() >= MIN_GROUP:
        return []
    return [f"> **Too few participants to test.** Kruskal-Wallis's p needs about {MIN_GROUP} participants in every condition "
            f"(its chi-square approximation); here the smallest condition has {kruskal.smallest.min()}: read H and p as a "
            "description of these data, not as evidence of a difference.", ""]


def _table(table: pd.DataFrame, labels: Mapping[str, str], arbitrators: Mapping[str, str]) -> list[str]:
    """Rows are conditions (with their arbitrator); each cell `mean (sd)`."""
    columns = list(dict.fromkeys(c for c, _ in table.columns))
    header = ["Condition", "Arbitrator", *(labels.get(c, c) for c in columns)]
    rows = [[condition, arbitrators[condition], *(_cell(table.loc[condition, (c, "mean")], table.loc[condition, (c, "sd")]) for c in columns)]
            for condition in table.index]
    return _markdown(header, rows)


def _cell(mean: float, sd: float) -> str:
    if np.isnan(mean):
        return "-"
    return f"{mean:.2f} ({sd:.2f})" if not np.isnan(sd) else f"{mean:.2f}"


def _plain(frame: pd.DataFrame, formats: Mapping[str, str]) -> list[str]:
    rows = [[("-" if isinstance(v, float) and np.isnan(v) else formats[k].format(v)) for k, v in row.items()] for row in frame.to_dict("records")]
    return _markdown(list(formats), rows)


def _markdown(header: list[str], rows: list[list[str]]) -> list[str]:
    return ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)] + ["| " + " | ".join(map(str, r)) + " |" for r in rows]
