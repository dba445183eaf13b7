"""The table `blendbench` prints: a header naming every setting of the run's condition, then one line per condition."""

from __future__ import annotations

from blendbench.evaluation.condition import ConditionResult
from blendbench.reports.selection import labels
from blendbench.tasks import TARGET, get_task

_REACHER_COLUMNS = (  # no pad on the reacher: success (the target reached) gets the interval; no pad or hover columns
    ("reward", "reward (95% CI)", "{s.mean:8.1f} ± {s.std:5.1f} [{s.ci_low:6.1f}, {s.ci_high:6.1f}]"),
    ("time_per_episode_s", "time s", "{s.mean:6.2f}"),
    ("crash_rate", "crash", "{s.mean:5.2f}"),
    ("success_rate", "reached (95% CI)", "{s.mean:4.2f} [{s.ci_low:4.2f}, {s.ci_high:4.2f}]"),
    ("timeout_rate", "timeout", "{s.mean:7.2f}"),
    ("delta_actions_per_min", "Δa/min", "{s.mean:7.1f}"),
    ("copilot_share", "copilot", "{s.mean:7.2f}"),
    ("agreement", "agree", "{s.mean:5.2f}"),
)
_COLUMNS = (
    ("reward", "reward (95% CI)", "{s.mean:8.1f} ± {s.std:5.1f} [{s.ci_low:6.1f}, {s.ci_high:6.1f}]"),
    ("time_per_episode_s", "time s", "{s.mean:6.2f}"),
    ("crash_rate", "crash", "{s.mean:5.2f}"),
    ("success_rate", "success", "{s.mean:7.2f}"),
    ("pad_rate", "on pad (95% CI)", "{s.mean:4.2f} [{s.ci_low:4.2f}, {s.ci_high:4.2f}]"),
    ("timeout_rate", "timeout", "{s.mean:7.2f}"),
    ("hover_rate", "hover", "{s.mean:5.2f}"),
    ("delta_actions_per_min", "Δa/min", "{s.mean:7.1f}"),
    ("copilot_share", "copilot", "{s.mean:7.2f}"),
    ("agreement", "agree", "{s.mean:5.2f}"),
)


def format_table(results: list[ConditionResult]) -> str:
    """A plain-text table: reward as mean ± std [95% bootstrap CI], on pad (the reacher: reached) with its Wilson interval, the others as means.

    The title line gives the env, pilot, copilot, seed and episodes, then every
    other setting the conditions share that is not at its default (`identity.py`),
    and the copilot checkpoint's hash; `hover` is the rate of timeouts that end over the pad.
    """
    first = results[0]
    scope = f"last {first.last_n} of {first.episodes}" if first.last_n else f"{first.episodes}"
    title = f"env={first.env} pilot={first.pilot} copilot={first.copilot} seed={first.seed} episodes={scope}"
    named = {f"env={first.env}", f"pilot={first.pilot}", f"copilot={first.copilot}", f"episodes={first.episodes}", f"last_n={first.last_n}"}
    others = [t for t in first.identity.shared().split(" ") if t not in named]
    if others:
        title += "  non-default: " + " ".join(others)
    if first.identity.copilot_sha:
        title += f"  (copilot sha256 {first.identity.copilot_sha})"
    columns = _REACHER_COLUMNS if get_task(first.env).goal == TARGET else _COLUMNS
    header = ["condition"] + [name for _, name, _ in columns]
    names = labels([(r.identity.condition, r.identity.copilot_sha) for r in results])
    lines = [[name] + [fmt.format(s=r.summaries[key]) for key, _, fmt in columns] for name, r in zip(names, results)]
    widths = [max(len(row[i]) for row in [header] + lines) for i in range(len(header))]
    render = lambda row: "  ".join(cell.rjust(w) if i else cell.ljust(w) for i, (cell, w) in enumerate(zip(row, widths)))
    rule = "-" * max(len(render(header)), len(title))
    return "\n".join([title, rule, render(header), rule] + [render(row) for row in lines] + [rule])
