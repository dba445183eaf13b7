"""The tables by pilot: every condition's metrics pooled over its seeds, each pilot's β plot above its table.

A table a pilot (`<task>-<pilot>.png` above it where the pilot flew Aβ, BL and AI);
the columns are the task's metrics (`Task.metrics`: nothing about the pad on a task without one).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

from blendbench.reports.lander import LanderBoard
from blendbench.reports.markdown import table
from blendbench.reports.plots import PANELS, plot_beta_sweep
from blendbench.reports.selection import Records
from blendbench.stats.pooling import Pooled, pool_records
from blendbench.tasks import LANDER, Task

COLUMNS = (
    ("reward", "reward", "{p.mean:.1f} [{p.ci_low:.1f}, {p.ci_high:.1f}]"),
    ("crash_rate", "crash", "{p.mean:.2f}"),
    ("success_rate", "success", "{p.mean:.2f}"),
    ("pad_rate", "on pad", "{p.mean:.2f} [{p.ci_low:.2f}, {p.ci_high:.2f}]"),
    ("timeout_rate", "timeout", "{p.mean:.2f}"),
    ("hover_rate", "hover over pad", "{p.mean:.2f}"),
    ("time_per_episode_s", "time s", "{p.mean:.2f}"),
    ("delta_actions_per_min", "Δa/min", "{p.mean:.0f}"),
    ("copilot_share", "copilot share", "{p.mean:.2f}"),
    ("agreement", "agreement", "{p.mean:.2f}"),
)
_WITH_INTERVAL = {"reward"} | {m for m, _, fmt in COLUMNS if "ci_low" in fmt}
_UNBOOTSTRAPPED = 1  # table cells that show only a mean need no bootstrap


def _columns(task: Task) -> tuple:
    return tuple(c for c in COLUMNS if c[0] in task.metrics)


def _pooled(conditions: Mapping[str, Records], metrics: Sequence[str]) -> list[tuple[str, dict[str, Pooled]]]:
    """Each condition (label -> records) with its metrics pooled over its seeds; only the shown intervals are bootstrapped."""
    return [(label, {m: pool_records(g, m, resamples=g[0]["bootstrap"] if m in _WITH_INTERVAL else _UNBOOTSTRAPPED) for m in metrics})
            for label, g in conditions.items()]


def pilot_tables(by_pilot: Mapping[str, Mapping[str, Records]], out_dir: Path, subtitle: str, task: Task, level: str) -> list[str]:
    """A table a pilot (`by_pilot`: pilot -> its conditions), under `level` headings; writes each pilot's β plot."""
    columns, text = _columns(task), []
    panels = tuple(p for p in PANELS if p[0] in task.metrics)
    for pilot, conditions in by_pilot.items():
        pooled = _pooled(conditions, [m for m, _, _ in columns])
        text += ["", f"{level} pilot = {pilot}", ""]
        by_name = dict(pooled)
        abeta = [(g[0]["beta"], by_name[label]) for label, g in conditions.items() if g[0]["arbitrator"] == "abeta"]
        if abeta and "bl" in by_name and "ai" in by_name:
            png = plot_beta_sweep(pilot, abeta, by_name["bl"], by_name["ai"], out_dir / f"{task.name}-{pilot}.png", subtitle, panels)
            text += [f"![{pilot}: metrics against β]({png.name})", ""]
        body = [[label] + [fmt.format(p=p[m]) for m, _, fmt in columns] for label, p in pooled]
        text += table(["condition"] + [name for _, name, _ in columns], body)
    return text


def section(lander: LanderBoard) -> list[str]:
    """The discrete lander's tables by pilot."""
    subtitle = f"copilot=paper, {lander.episodes} episodes × seeds {lander.seeds}"
    return pilot_tables(lander.by_pilot, lander.out_dir, subtitle, LANDER, "##")
