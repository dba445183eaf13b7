"""The table `blendbench` prints: a header naming every setting of the run's condition, one line per condition, and a legend.

Each column header says what its cells hold; the legend under the table says what
each short name means. Only the metrics that mean something on the run's task are
columns (`Task.metrics`: no pad, no `on pad` or `hover`).
"""

from __future__ import annotations

import numpy as np

from blendbench.arbitrators import BLEND, SOURCES
from blendbench.evaluation.condition import ConditionResult
from blendbench.reports.selection import labels
from blendbench.tasks import get_task

_BLEND = SOURCES.index(BLEND)
_MEAN_SD_CI = "{s.mean:8.1f} ± {s.std:5.1f} [{s.ci_low:6.1f}, {s.ci_high:6.1f}]"
_RATE_CI = "{s.mean:4.2f} [{s.ci_low:4.2f}, {s.ci_high:4.2f}]"
_COLUMNS = {  # metric: (header, cell); the task's headline rate (`_headline`) gets its interval instead
    "reward": ("reward mean ± sd [95% CI]", _MEAN_SD_CI),
    "time_per_episode_s": ("s/episode", "{s.mean:6.2f}"),
    "crash_rate": ("crash", "{s.mean:5.2f}"),
    "success_rate": ("success", "{s.mean:7.2f}"),
    "pad_rate": ("on pad", "{s.mean:4.2f}"),
    "timeout_rate": ("timeout", "{s.mean:7.2f}"),
    "hover_rate": ("hover", "{s.mean:5.2f}"),
    "delta_actions_per_min": ("Δa/min", "{s.mean:7.1f}"),
    "copilot_share": ("copilot", "{s.mean:7.2f}"),
    "agreement": ("agree", "{s.mean:5.2f}"),
}
_HEADLINE = {"pad_rate": "on pad [95% CI]", "success_rate": "reached [95% CI]"}  # the headline rate's header (`_headline`)
LEGEND = (
    "reward: mean ± sd [95% bootstrap CI of the mean]; rates: share of episodes, [95% Wilson CI]; timeout: hit the step "
    "limit{hover}; Δa/min: changes of the executed action per minute; copilot: share of steps executing the copilot's "
    "proposal (β: every step blended, with the copilot's weight β); agree: share of steps on which both proposed the same action"
)


def format_table(results: list[ConditionResult]) -> str:
    """The title line, the table and its legend.

    The title line gives the env, pilot, copilot, seed and episodes, then every
    other setting the conditions share that is not at its default (`identity.py`),
    and the copilot checkpoint's hash.
    """
    names = labels([(r.identity.condition, r.identity.copilot_sha) for r in results])
    return render(results[0].env, _title(results[0]), names, [cells(r) for r in results])


def cells(result: ConditionResult) -> list[str]:
    """`result`'s cells, one per metric of its task, in the table's order (what a sweep's job leaves for its combined table)."""
    metrics = get_task(result.env).metrics
    return [_cell(result, m, m == _headline(metrics)) for m in metrics]


def render(env: str, title: str, names: list[str], rows: list[list[str]]) -> str:
    """The table of task `env`: `title`, the header, one line per name and its `cells`, and the legend."""
    metrics = get_task(env).metrics
    header = ["condition"] + [_HEADLINE[m] if m == _headline(metrics) else _COLUMNS[m][0] for m in metrics]
    lines = [[name, *row] for name, row in zip(names, rows)]
    widths = [max(len(row[i]) for row in [header] + lines) for i in range(len(header))]
    line = lambda row: "  ".join(cell.rjust(w) if i else cell.ljust(w) for i, (cell, w) in enumerate(zip(row, widths)))
    rule = "-" * max(len(line(header)), len(title))
    legend = LEGEND.format(hover="; hover: timed out over the pad" if "hover_rate" in metrics else "")
    return "\n".join([title, rule, line(header), rule] + [line(row) for row in lines] + [rule, legend])


def _headline(metrics: tuple[str, ...]) -> str:
    """The task's headline rate, which gets its interval: the pad tasks' `pad_rate`, the reacher's `success_rate`."""
    return "pad_rate" if "pad_rate" in metrics else "success_rate"


def _title(first: ConditionResult) -> str:
    scope = f"last {first.last_n} of {first.episodes}" if first.last_n else f"{first.episodes}"
    title = f"env={first.env} pilot={first.pilot} copilot={first.copilot} seed={first.seed} episodes={scope}"
    named = {f"env={first.env}", f"pilot={first.pilot}", f"copilot={first.copilot}", f"episodes={first.episodes}", f"last_n={first.last_n}"}
    others = [t for t in first.identity.shared().split(" ") if t not in named]
    if others:
        title += "  non-default: " + " ".join(others)
    if first.identity.copilot_sha:
        title += f"  (copilot sha256 {first.identity.copilot_sha})"
    return title


def _cell(result: ConditionResult, metric: str, headline: bool) -> str:
    """`metric`'s cell; the copilot share of a rule that blends every step (linear blending) is its weight, `β 0.50`."""
    if metric == "copilot_share" and "beta" in result.params and _always_blended(result):
        return f"β {result.params['beta']:.2f}"
    return (_RATE_CI if headline else _COLUMNS[metric][1]).format(s=result.summaries[metric])


def _always_blended(result: ConditionResult) -> bool:
    """Whether every step of every episode of `result` executed a blend of both proposals (False without episodes)."""
    return bool(result.episode_log) and all(np.all(ep.sources == _BLEND) for ep in result.episode_log)
