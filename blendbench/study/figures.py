"""The analysis' figures (matplotlib, PNG): Table I's measures, Table II, Table III, and the correlations."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import pandas as pd

from blendbench.study.analysis import CORRELATIONS, TABLE1


def plot_all(values: pd.DataFrame, tables: Mapping[str, pd.DataFrame], conditions: Sequence[str], out: Path) -> list[Path]:
    """Write every figure that has data to `out`; return their paths."""
    import matplotlib

    matplotlib.use("Agg")
    paths = []
    for name, title in (("table1", "Performance and workload"), ("table2", "NASA-TLX relative to BL1"), ("table3", "Physiology")):
        if not tables[name].empty:
            paths.append(_bars(tables[name], title, out / f"{name}.png", TABLE1 if name == "table1" else {}))
    paths.append(_scatter(values, out / "correlations.png"))
    return paths


def _bars(table: pd.DataFrame, title: str, path: Path, labels: Mapping[str, str]) -> Path:
    """One panel per column: mean per condition with sd error bars."""
    import matplotlib.pyplot as plt

    columns = list(dict.fromkeys(c for c, _ in table.columns))
    ncols = min(4, len(columns))
    nrows = -(-len(columns) // ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.2 * ncols, 3.0 * nrows), squeeze=False)
    for ax in axes.flat[len(columns):]:
        ax.set_visible(False)
    for ax, column in zip(axes.flat, columns):
        ax.bar(table.index, table[(column, "mean")], yerr=table[(column, "sd")].fillna(0), capsize=3, color="#4c72b0")
        ax.set_title(labels.get(column, column), fontsize=9)
        ax.tick_params(axis="x", labelrotation=60, labelsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def _scatter(values: pd.DataFrame, path: Path) -> Path:
    """Reward against workload, HR, HRV and RR, one colour per condition."""
    import matplotlib.pyplot as plt

    flown = values[values.human]
    fig, axes = plt.subplots(1, len(CORRELATIONS), figsize=(3.2 * len(CORRELATIONS), 3.2), squeeze=False)
    for ax, (x, y) in zip(axes[0], CORRELATIONS):
        for condition, group in flown.groupby("condition", sort=False):
            if x in group:
                ax.scatter(group[x], group[y], label=condition, s=18)
        ax.set_xlabel(TABLE1.get(x, x))
        ax.set_ylabel(TABLE1.get(y, y))
    handles, names = axes[0][0].get_legend_handles_labels()
    if names:
        fig.legend(handles, names, loc="upper right", fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
