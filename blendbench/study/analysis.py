"""`blendbench-study analyze`: the paper's Tables I-III and its statistics, from a study folder.

Every number starts from one value per participant and condition (`per_participant`):

| table | value per participant and condition | then, per condition |
|---|---|---|
| I | the mean over the trial's last `last_n` episodes (the paper: 30 of 100) of reward, time per episode, crash / success / on-pad rates, Δactions per minute (changes of the executed action); workload: the TLX after the trial (raw by default) | mean (sd) across participants |
| II | each NASA-TLX subscale minus the participant's own rating after BL1 | mean (sd) |
| III | the mean HR, HRV, RR over the trial | mean (sd) |

Statistics (scipy): a Kruskal-Wallis test per measure across the conditions a
person flew (the paper's H(5): six groups, the AI trial left out), and Spearman
correlations over all (participant, condition) pairs a person flew: workload,
HR, HRV and RR against reward. sd is the sample standard deviation (n - 1).
Kruskal-Wallis's p comes from its chi-square approximation, which needs about
`MIN_GROUP` participants in every condition; each test records its smallest
group, and the report says where a test had fewer (`study/report.py`).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from blendbench.errors import BlendbenchError
from blendbench.study.study_data import StudyData, load_study
from blendbench.study.tlx import SUBSCALES

TABLE1 = {
    "reward": "Reward",
    "time_per_episode_s": "Time per episode (s)",
    "crash_rate": "Crash rate",
    "success_rate": "Success rate",
    "pad_rate": "Land on pad",
    "delta_actions_per_min": "Δ actions / min",
    "workload": "Workload",
}
PHYSIO = ("HR", "HRV", "RR")
CORRELATIONS = (("workload", "reward"), ("HR", "reward"), ("HRV", "reward"), ("RR", "reward"))
BASELINE = "BL1"
MIN_GROUP = 5  # participants per condition below which a Kruskal-Wallis p tests nothing (its chi-square approximation)


def per_participant(data: StudyData, last_n: int, workload: str = "raw") -> pd.DataFrame:
    """One row per (participant, condition): the trial's columns, its last `last_n` episodes' mean metrics, `workload`."""
    if last_n < 1:
        raise BlendbenchError(f"--last-n {last_n} is not allowed: it must be >= 1")
    episodes = data.episodes
    count = episodes.groupby(["participant", "condition"]).episode.transform("max") + 1
    last = episodes[episodes.episode >= count - last_n]
    metrics = [m for m in TABLE1 if m != "workload"]
    means = last.groupby(["participant", "condition"], as_index=False)[metrics].mean()
    values = data.trials.merge(means, on=["participant", "condition"])
    values["workload"] = values[f"tlx_{workload}"]
    return values


def summarize(values: pd.DataFrame, columns: Sequence[str], conditions: Sequence[str]) -> pd.DataFrame:
    """Per condition (rows, in `conditions` order), the mean and sd across participants of each column."""
    grouped = values.groupby("condition")[list(columns)]
    mean, sd = grouped.mean(), grouped.std(ddof=1)
    rows = [c for c in conditions if c in mean.index]
    return pd.DataFrame({(c, stat): frame.loc[rows, c] for c in columns for stat, frame in (("mean", mean), ("sd", sd))}, index=rows)


def table1(values: pd.DataFrame, conditions: Sequence[str]) -> pd.DataFrame:
    return summarize(values, list(TABLE1), conditions)


def table2(values: pd.DataFrame, conditions: Sequence[str], baseline: str = BASELINE) -> pd.DataFrame:
    """TLX subscales relative to each participant's `baseline` ratings (the baseline row left out)."""
    rated = values.dropna(subset=list(SUBSCALES)).set_index(["participant", "condition"])[list(SUBSCALES)]
    if baseline not in rated.index.get_level_values("condition"):
        return pd.DataFrame()
    relative = rated.sub(rated.xs(baseline, level="condition"), level="participant").reset_index()
    return summarize(relative, SUBSCALES, [c for c in conditions if c != baseline])


def table3(values: pd.DataFrame, conditions: Sequence[str]) -> pd.DataFrame:
    """Empty where no physiology was recorded."""
    measured = [c for c in PHYSIO if c in values and values[c].notna().any()]
    return summarize(values[values.human], measured, conditions) if measured else pd.DataFrame()


def kruskal_tests(values: pd.DataFrame, measures: Sequence[str]) -> pd.DataFrame:
    """H, its degrees of freedom and p per measure (that was measured), across the conditions a person flew; `smallest`:
    the fewest participants in one condition (below `MIN_GROUP` the p means nothing)."""
    flown = values[values.human]
    rows = []
    for measure in (m for m in measures if m in values):
        groups = [g[measure].dropna().to_numpy() for _, g in flown.groupby("condition")]
        groups = [g for g in groups if len(g)]
        if not groups:
            continue  # not measured (no physiology, no TLX)
        h, p = _kruskal(groups)
        rows.append({"measure": measure, "H": h, "df": len(groups) - 1, "p": p, "groups": len(groups), "n": sum(map(len, groups)),
                     "smallest": min(map(len, groups))})
    return pd.DataFrame(rows)


def spearman_tests(values: pd.DataFrame, pairs: Sequence[tuple[str, str]] = CORRELATIONS) -> pd.DataFrame:
    """rho and p of each (x, y) over the (participant, condition) pairs a person flew that have both."""
    flown = values[values.human]
    rows = []
    for x, y in pairs:
        both = flown[[x, y]].dropna() if x in flown and y in flown else pd.DataFrame(columns=[x, y])
        rho, p = _spearman(both[x], both[y])
        rows.append({"x": x, "y": y, "rho": rho, "p": p, "n": len(both)})
    return pd.DataFrame(rows)


def _spearman(x: pd.Series, y: pd.Series) -> tuple[float, float]:
    if len(x) < 3 or x.nunique() < 2 or y.nunique() < 2:
        return np.nan, np.nan  # too few points, or a constant: no correlation to speak of
    rho, p = stats.spearmanr(x, y)
    return float(rho), float(p)


def _kruskal(groups: list[np.ndarray]) -> tuple[float, float]:
    if len(groups) < 2 or len(np.unique(np.concatenate(groups))) < 2:
        return np.nan, np.nan  # scipy refuses identical values; there is nothing to test
    h, p = stats.kruskal(*groups)
    return float(h), float(p)


def parse_channels(text: str) -> dict[str, str]:
    """`HR=HeartRate,RR=BreathingRate` -> {"HR": "HeartRate", "RR": "BreathingRate"}: Table III's columns and their channel labels."""
    pairs = [item.split("=", 1) for item in text.split(",") if item]
    if not pairs or any(len(p) != 2 or p[0] not in PHYSIO or not p[1] for p in pairs):
        raise BlendbenchError(f"--physio-channels {text!r} is not allowed: give COLUMN=label pairs, COLUMN one of {', '.join(PHYSIO)}")
    return dict(pairs)


def analyze_study(study_dir: Path, out: Path | None, last_n: int = 30, workload: str = "raw",
                  physio_channels: Mapping[str, str] | None = None, say: Callable[[str], None] = lambda line: None) -> str:
    """Write the tables (markdown, CSV), the tests and the figures to `out` (default STUDY_DIR/analysis); return the
    markdown. `say` hears a line before each step that can take a while (the tables and tests, the figures), once
    the folder has been read (a refusal stays one line)."""
    from blendbench.study.figures import plot_all
    from blendbench.study.report import markdown_report

    channels = dict(physio_channels or {c: c for c in PHYSIO})
    data = load_study(Path(study_dir), channels)
    out = Path(out) if out is not None else Path(study_dir) / "analysis"
    say(f"{study_dir}: trials read; the tables and tests ...")
    out.mkdir(parents=True, exist_ok=True)
    values = per_participant(data, last_n, workload)
    conditions = data.conditions
    tables = {
        "table1": table1(values, conditions),
        "table2": table2(values, conditions),
        "table3": table3(values, conditions),
    }
    tests = {
        "kruskal": kruskal_tests(values, list(TABLE1) + list(PHYSIO)),
        "spearman": spearman_tests(values),
    }
    values.to_csv(out / "per_participant.csv", index=False)
    for name, table in tables.items():
        _flat(table).to_csv(out / f"{name}.csv")
    for name, table in tests.items():
        table.to_csv(out / f"{name}.csv", index=False)
    say(f"tables and tests written to {out}; drawing the figures ...")
    figures = plot_all(values, tables, conditions, out)
    report = markdown_report(data, values, tables, tests, figures, last_n, workload)
    (out / "report.md").write_text(report)
    return report


def _flat(table: pd.DataFrame) -> pd.DataFrame:
    """`reward_mean, reward_sd, ...` columns for a CSV."""
    flat = table.copy()
    flat.columns = [f"{column}_{stat}" for column, stat in table.columns]
    flat.index.name = "condition"
    return flat
