"""`blendbench-publish`: regenerate the published leaderboard, its tables and its plots.

    blendbench-publish                   # the full sweep (about 12 M env steps), then README.md and the plots
    blendbench-publish --render-only     # only README.md and the plots, from the CSV as it is

The sweep is one Hydra multirun of `blendbench` on the joblib launcher:
every arbitrator of `conf/comparison/published.yaml` (bl, ai, hoai, Aβ at β 0.1..0.9,
qblend at α 0..1) × every simulated pilot × 3 seeds × 100 episodes, each job
upserting its rows into `leaderboards/lunarlander.csv`. Then the rows are pooled
over seeds (`pooling.py`) into `leaderboards/README.md` and one PNG per pilot.

The README also shows Reddy et al.'s tables when their CSVs are there (written by
`benchmarks/reddy_tables.py`, docs/reddy.md, which re-renders the README itself):
the α sweep (`lunarlander-qblend.csv`, with its plot `lunarlander-qblend.png`)
and the cross-evaluation (`lunarlander-cross.csv`).
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

from blendbench.atomic import atomic_write
from blendbench.errors import BlendbenchError, one_line_errors
from blendbench.evaluation.leaderboard import read_leaderboard
from blendbench.provenance import git_commit
from blendbench.evaluation.plots import plot_beta_sweep
from blendbench.evaluation.pooling import Pooled, group_conditions, pool

PILOTS = ("optimal", "noisy", "laggy", "noop", "sensor")
COLUMNS = (
    ("reward", "reward", "{p.mean:.1f} [{p.ci_low:.1f}, {p.ci_high:.1f}]"),
    ("crash_rate", "crash", "{p.mean:.2f}"),
    ("success_rate", "success", "{p.mean:.2f}"),
    ("pad_rate", "on pad", "{p.mean:.2f}"),
    ("time_per_episode_s", "time s", "{p.mean:.2f}"),
    ("delta_actions_per_min", "Δa/min", "{p.mean:.0f}"),
    ("copilot_share", "copilot share", "{p.mean:.2f}"),
    ("agreement", "agreement", "{p.mean:.2f}"),
)
QBLEND_BOARD, QBLEND_PLOT, CROSS_BOARD = "lunarlander-qblend.csv", "lunarlander-qblend.png", "lunarlander-cross.csv"
SWEEP_METRICS = (("reward", "reward"), ("success_rate", "success"), ("pad_rate", "on pad"), ("crash_rate", "crash"))


def sweep_command(board: Path, episodes: int, seeds: str, pilots: str, jobs: int, sweep_dir: Path) -> list[str]:
    """The Hydra multirun that fills the published leaderboard."""
    blendbench = Path(sys.executable).with_name("blendbench")
    return [
        str(blendbench), "-m", "hydra/launcher=joblib", f"hydra.launcher.n_jobs={jobs}", f"hydra.sweep.dir={sweep_dir}",
        "comparison=published", f"pilot={pilots}", f"seed={seeds}", f"episodes={episodes}",
        f"leaderboard.path={board.resolve()}", "progress=false",
    ]


def _label(row: dict[str, str]) -> str:
    params = " ".join(f"{k}={row[k]}" for k in ("beta", "alpha") if row[k])
    return f"{row['arbitrator']} {params}".strip()


def _pooled_conditions(rows: list[dict[str, str]], pilot: str) -> list[tuple[dict[str, str], dict[str, Pooled]]]:
    conditions = [g for g in group_conditions(rows).values() if g[0]["pilot"] == pilot]
    order = {"bl": 0, "ai": 1, "hoai": 2, "abeta": 3, "qblend": 4}
    conditions.sort(key=lambda g: (order.get(g[0]["arbitrator"], 9), g[0]["arbitrator"], float(g[0]["beta"] or 0), float(g[0]["alpha"] or 0)))
    return [(g[0], {metric: pool(g, metric) for metric, _, _ in COLUMNS}) for g in conditions]


def _markdown(header: list[str], body: list[list[str]]) -> list[str]:
    """A markdown table."""
    return ["| " + " | ".join(header) + " |", "|---" * len(header) + "|"] + ["| " + " | ".join(cells) + " |" for cells in body]


def _table(conditions) -> list[str]:
    header = ["condition"] + [name for _, name, _ in COLUMNS]
    return _markdown(header, [[_label(row)] + [fmt.format(p=pooled[m]) for m, _, fmt in COLUMNS] for row, pooled in conditions])


def _interval(p: Pooled, metric: str) -> str:
    """The mean and its 95% interval: rewards to 0.1, rates to 0.01."""
    digits = 1 if metric == "reward" else 2
    return f"{p.mean:.{digits}f} [{p.ci_low:.{digits}f}, {p.ci_high:.{digits}f}]"


def _pilot_order(pilot: str) -> tuple[int, str]:
    return (PILOTS.index(pilot) if pilot in PILOTS else len(PILOTS), pilot)


def _scope(rows: list[dict[str, str]]) -> str:
    """What a table's conditions were run with: '100 episodes per condition, seed 0' (or 'seeds 0, 1')."""
    episodes = sorted({r["last_n"] or r["episodes"] for r in rows}, key=int)
    seeds = sorted({r["seed"] for r in rows}, key=int)
    return f"{' or '.join(episodes)} episodes per condition, seed{'s' if len(seeds) > 1 else ''} {', '.join(seeds)}"


def _pooled_groups(rows: list[dict[str, str]], metrics) -> list[tuple[dict[str, str], dict[str, Pooled]]]:
    """Each condition of `rows` (its first row) with `metrics` pooled over its seeds."""
    return [(g[0], {m: pool(g, m) for m in metrics}) for g in group_conditions(rows).values()]


def _qblend_section(board: Path, out_dir: Path) -> list[str]:
    """Reddy's Table 1 style: per pilot and copilot, every α's metrics (the best α by mean reward marked), and a summary."""
    rows = [r for r in read_leaderboard(board) if r["arbitrator"] == "qblend" and r["alpha"]]
    if not rows:
        return []
    sweeps: dict[tuple[str, str], list[tuple[float, dict[str, Pooled]]]] = {}
    for row, pooled in _pooled_groups(rows, [m for m, _ in SWEEP_METRICS]):
        sweeps.setdefault((row["pilot"], row["copilot"]), []).append((float(row["alpha"]), pooled))
    order = sorted(sweeps, key=lambda key: (_pilot_order(key[0]), key[1]))
    best = {key: max(sweeps[key], key=lambda point: point[1]["reward"].mean)[0] for key in order}
    text = [
        "",
        "## Reddy et al.'s copilots: the α sweep (qblend)",
        "",
        f"From [`{board.name}`]({board.name}), written by `benchmarks/reddy_tables.py` ([docs/reddy.md](../docs/reddy.md#tables)):",
        f"each pilot with its own Reddy copilot under `qblend` at each α (α = 1: the pilot alone), {_scope(rows)}.",
        "The best α of a pilot is the one with the best mean reward (Reddy's rule). Each value is the mean and its",
        "95% interval (normal approximation over the pooled episodes).",
        "",
    ]
    if (out_dir / QBLEND_PLOT).exists():
        text += [f"![reward, success, on-pad and crash rates against α]({QBLEND_PLOT})", ""]
    summary = []
    for key in order:
        at = dict(sweeps[key])
        cells = [key[0], key[1], f"{best[key]:g}"] + [_interval(at[best[key]][m], m) for m, _ in SWEEP_METRICS]
        summary.append(cells + [_interval(at[1.0]["reward"], "reward") if 1.0 in at else "—"])
    header = ["pilot", "copilot", "best α"] + [f"{name} at best α" if m == "reward" else name for m, name in SWEEP_METRICS]
    text += _markdown(header + ["reward at α = 1 (the pilot alone)"], summary)
    for key in order:
        body = [[f"**{alpha:g}** (best)" if alpha == best[key] else f"{alpha:g}"] + [_interval(pooled[m], m) for m, _ in SWEEP_METRICS]
                for alpha, pooled in sorted(sweeps[key], key=lambda point: point[0])]
        text += ["", f"### pilot = {key[0]}, copilot = {key[1]}", ""] + _markdown(["α"] + [name for _, name in SWEEP_METRICS], body)
    return text


def _cross_section(board: Path) -> list[str]:
    """Reddy's Table 2: each copilot (at its arbitrator and α) × each pilot, success and crash rates."""
    rows = read_leaderboard(board)
    if not rows:
        return []

    def arbitration(row: dict[str, str]) -> str:
        return f"α {row['alpha']}" if row["arbitrator"] == "qblend" and row["alpha"] and not row["params"] else _label(row)

    cells = {(row["copilot"], arbitration(row), row["pilot"]): pooled for row, pooled in _pooled_groups(rows, ["success_rate", "crash_rate"])}
    copilots = sorted({(c, label) for c, label, _ in cells})
    pilots = sorted({p for _, _, p in cells}, key=_pilot_order)
    text = [
        "",
        "## Reddy et al.'s copilots: cross-evaluation (Reddy's Table 2)",
        "",
        f"From [`{board.name}`]({board.name}), written by `benchmarks/reddy_tables.py` ([docs/reddy.md](../docs/reddy.md#tables)):",
        f"each Reddy copilot (rows, at the α it was trained with) with each pilot flying (columns), {_scope(rows)}.",
        "Bold: the copilot trained with that pilot. Each value is the mean and its 95% interval (normal approximation",
        "over the pooled episodes).",
    ]
    for metric, name in (("success_rate", "success rate"), ("crash_rate", "crash rate")):
        body = []
        for copilot, label in copilots:
            row = [f"{copilot} ({label})"]
            for pilot in pilots:
                value = _interval(cells[copilot, label, pilot][metric], metric) if (copilot, label, pilot) in cells else "—"
                row.append(f"**{value}**" if copilot == f"reddy_{pilot}" else value)
            body.append(row)
        text += ["", f"### {name}", ""] + _markdown(["copilot \\ pilot"] + pilots, body)
    return text


def reddy_sections(out_dir: Path) -> dict[str, list[str]]:
    """The README's sections for Reddy's α sweep and cross-evaluation, by the CSV in `out_dir` each comes from (if there)."""
    sections = {QBLEND_BOARD: _qblend_section(out_dir / QBLEND_BOARD, out_dir), CROSS_BOARD: _cross_section(out_dir / CROSS_BOARD)}
    return {name: lines for name, lines in sections.items() if lines}


def render(board: Path, out_dir: Path) -> Path:
    """Write `README.md` and one plot per pilot into `out_dir`; Reddy's tables too, where their CSVs are in `out_dir`."""
    rows = [r for r in read_leaderboard(board) if r["copilot"] == "paper"]
    if not rows:
        raise BlendbenchError(f"leaderboard {board} has no rows for the paper copilot: run blendbench-publish without --render-only")
    first = rows[0]
    seeds = sorted({r["seed"] for r in rows}, key=int)
    subtitle = f"copilot=paper, {first['episodes']} episodes × seeds {','.join(seeds)}"
    reddy = reddy_sections(out_dir)
    sources = [board.name, *reddy]
    links = [f"[`{name}`]({name})" for name in sources]
    links = ", ".join(links[:-1]) + " and " + links[-1] if len(links) > 1 else links[0]
    text = [
        "# Leaderboards",
        "",
        f"Generated by `blendbench-publish` from {links} (commit {git_commit()}): do not edit by hand.",
        f"Every condition of the tables by pilot: the shipped paper copilot, {first['episodes']} episodes for each of the seeds"
        f" {', '.join(seeds)}." + (" Reddy et al.'s copilots come at the end." if reddy else ""),
        "Each value is the mean over all of a condition's episodes; reward shows the 95% interval of that mean",
        "(normal approximation over the pooled episodes). The CSV has one row per seed, each with its own bootstrap",
        "interval and every metric's standard deviation. Metrics are defined in [docs/concepts.md](../docs/concepts.md#metrics).",
    ]
    for pilot in PILOTS:
        conditions = _pooled_conditions(rows, pilot)
        if not conditions:
            continue
        text += ["", f"## pilot = {pilot}", ""]
        by_name = {_label(r): p for r, p in conditions}
        abeta = [(float(r["beta"]), p) for r, p in conditions if r["arbitrator"] == "abeta"]
        if abeta and "bl" in by_name and "ai" in by_name:
            png = plot_beta_sweep(pilot, abeta, by_name["bl"], by_name["ai"], out_dir / f"lunarlander-{pilot}.png", subtitle)
            text += [f"![{pilot}: metrics against β]({png.name})", ""]
        text += _table(conditions)
    text += [line for lines in reddy.values() for line in lines]
    readme = out_dir / "README.md"
    atomic_write(readme, lambda file: file.write("\n".join(text) + "\n"), mode="w")
    return readme


@one_line_errors("blendbench-publish")
def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="blendbench-publish", description="Regenerate the published leaderboard, tables and plots.")
    parser.add_argument("--out", type=Path, default=Path("leaderboards"), help="folder of lunarlander.csv (default: leaderboards)")
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--seeds", default="0,1,2", help="comma-separated seeds (default: 0,1,2)")
    parser.add_argument("--pilots", default=",".join(PILOTS), help=f"comma-separated pilots (default: {','.join(PILOTS)})")
    parser.add_argument("--jobs", type=int, default=2, help="parallel joblib jobs (default: 2)")
    parser.add_argument("--render-only", action="store_true", help="skip the sweep; render README.md and plots from the CSVs as they are")
    args = parser.parse_args(argv)
    board = args.out / "lunarlander.csv"
    if not args.render_only:
        with tempfile.TemporaryDirectory(prefix="blendbench-publish-") as sweep_dir:
            done = subprocess.run(sweep_command(board, args.episodes, args.seeds, args.pilots, args.jobs, Path(sweep_dir)))
        if done.returncode != 0:
            raise BlendbenchError(f"the sweep failed (exit status {done.returncode}); the leaderboard keeps every row written so far")
    print(f"wrote {render(board, args.out)}")
