"""`blendbench-publish`: regenerate the published leaderboards, their per-episode datasets, tables, comparisons and plots.

    blendbench-publish                        # the discrete lander's full sweeps, then README.md, the paired CSVs and the plots
    blendbench-publish --env lunarreacher     # another task's sweep (`--env` takes a comma-separated list of tasks)
    blendbench-publish --render-only          # only the tables and plots, re-aggregated from the per-episode datasets
    blendbench-publish --out DIR --render-only    # the same for any folder of records (a researcher's own sweep)
    blendbench-publish --out DIR --restore-rows   # only the rows of conditions whose records have none (a run killed between its writes)

Each task has its board, `leaderboards/<task>.csv`, its per-episode records in
`<task>-episodes/` and its paired comparisons in `<task>-paired.csv`. README.md
has the discrete lander's sections first (below), then a section for every other
task whose board has records (`task_section`): its paired table and its table by
pilot, from the one sweep of its own comparison (`conf/comparison/<task>.yaml`).

The discrete lander's sweeps are Hydra multiruns of `blendbench` on the joblib launcher, each job
upserting its rows into `leaderboards/lunarlander.csv` and writing its episodes
to `leaderboards/lunarlander-episodes/`:

1. every arbitrator of `conf/comparison/published.yaml` (bl, ai, hoai, Aβ at β 0.1..0.9,
   qblend at α 0..1) × every simulated pilot × the seeds, with the shipped copilot (training seed 0);
2. the paper's conditions (`conf/comparison/paper.yaml`: bl, ai, hoai, Aβ 0.3 / 0.5 / 0.7,
   qblend at the pilot's best α from sweep 1) with the copilot's other training seeds;
3. the same with the laggy pilot at `pilot.lag_prob=0.85`, beside a published anchor (`anchor.py`).

Every table, interval and comparison is then computed from the per-episode
records (`episode_store.py`): pooled tables by pilot, `lunarlander-paired.csv`
and the H1 table (`comparisons.py`), the copilot seeds (`copilot_spread.py`).
The README also shows Reddy et al.'s tables when their CSVs are there (written by
`benchmarks/reddy_tables.py`, docs/reddy.md): the α sweep (`lunarlander-qblend.csv`,
with its plot `lunarlander-qblend.png`) and the cross-evaluation (`lunarlander-cross.csv`); and the
paper's Table I with simulated novices and adaptive β against A0.5 when theirs are there
(`lunarlander-novice.csv`, `lunarlander-adaptive.csv`, written by `benchmarks/novice_table1.py`).
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from collections.abc import Sequence
from pathlib import Path

from blendbench.files import atomic_write
from blendbench.errors import BlendbenchError, one_line_errors
from blendbench.reports.anchor import anchor_section
from blendbench.reports.comparisons import h1_section, paired_rows, task_paired_section, write_paired
from blendbench.reports.copilot_spread import copilot_section
from blendbench.results.episode_store import read_store, restore_rows, store_path
from blendbench.results.leaderboard import read_leaderboard
from blendbench.reports.novice_table1 import novice_section
from blendbench.reports.plots import PANELS, plot_beta_sweep
from blendbench.stats.pooling import Pooled, group_conditions, pool, pool_records
from blendbench.reports.reddy_seeds import copilot_seed, cross_tables, sweep_tables
from blendbench.reports.selection import PILOTS, Records, best_alpha, conditions_of, copilot_seeds, labels, paper_labels, tested_labels
from blendbench.provenance import git_commit
from blendbench.tasks import LANDER, PAD, TASKS, Task, get_task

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
QBLEND_BOARD, QBLEND_PLOT, CROSS_BOARD = "lunarlander-qblend.csv", "lunarlander-qblend.png", "lunarlander-cross.csv"
PAIRED_BOARD = "lunarlander-paired.csv"
SWEEP_METRICS = (("reward", "reward"), ("success_rate", "success"), ("pad_rate", "on pad"), ("crash_rate", "crash"))
ANCHOR_PILOT = ("laggy", ["pilot.lag_prob=0.85"])
PAD_ONLY = ("pad_rate", "hover_rate")  # columns that mean nothing on a task without a pad (always 0)
_UNBOOTSTRAPPED = 1  # table cells that show only a mean need no bootstrap


def sweep_command(board: Path, episodes: int, seeds: str, jobs: int, sweep_dir: Path, overrides: Sequence[str]) -> list[str]:
    """A Hydra multirun of `blendbench` on the joblib launcher, writing to `board` (and its per-episode folder)."""
    blendbench = Path(sys.executable).with_name("blendbench")
    return [
        str(blendbench), "-m", "hydra/launcher=joblib", f"hydra.launcher.n_jobs={jobs}", f"hydra.sweep.dir={sweep_dir}",
        *overrides, f"seed={seeds}", f"episodes={episodes}", f"leaderboard.path={board.resolve()}", "progress=false",
    ]


def _run_sweep(board: Path, episodes: int, seeds: str, jobs: int, overrides: Sequence[str]) -> None:
    with tempfile.TemporaryDirectory(prefix="blendbench-publish-") as sweep_dir:
        done = subprocess.run(sweep_command(board, episodes, seeds, jobs, Path(sweep_dir), overrides))
    if done.returncode != 0:
        raise BlendbenchError(f"the sweep {' '.join(overrides)} failed (exit status {done.returncode}); the leaderboard keeps every row written so far")


def run_sweeps(board: Path, episodes: int, seeds: str, pilots: Sequence[str], jobs: int, copilot_seeds: Sequence[int], copilot_eval_seeds: str) -> None:
    """The published sweeps (the module's docstring): the full comparison, the other copilot seeds (on `copilot_eval_seeds`), the laggy 0.85 anchor."""
    _run_sweep(board, episodes, seeds, jobs, ["comparison=published", f"pilot={','.join(pilots)}"])
    records = read_store(store_path(board))
    others = ",".join(str(k) for k in copilot_seeds if k != 0)
    for pilot in pilots:
        alpha = best_alpha(conditions_of(records, pilot))
        paper = ["comparison=paper", f"pilot={pilot}", f"alpha={alpha:g}"]
        if others:
            _run_sweep(board, episodes, copilot_eval_seeds, jobs, [*paper, f"copilot.seed={others}"])
        if pilot == ANCHOR_PILOT[0]:
            _run_sweep(board, episodes, seeds, jobs, [*paper, *ANCHOR_PILOT[1]])


def run_task_sweep(board: Path, task: Task, episodes: int, seeds: str, pilots: Sequence[str], jobs: int) -> None:
    """Another task's sweep: its own comparison (`conf/comparison/<task>.yaml`) × `pilots` × the seeds, with its own copilot."""
    _run_sweep(board, episodes, seeds, jobs, [f"env={task.name}", f"pilot={','.join(pilots)}"])


def _columns(task: Task) -> tuple:
    """The tables' columns on `task`: all of them on a pad task, none about the pad on the reacher."""
    return COLUMNS if task.goal == PAD else tuple(c for c in COLUMNS if c[0] not in PAD_ONLY)


def _pooled(conditions: dict[str, Records], metrics=tuple(m for m, _, _ in COLUMNS)) -> list[tuple[str, dict[str, Pooled]]]:
    """Each condition (label -> records) with its metrics pooled over its seeds; only reward and rates get intervals."""
    shown = {"reward"} | {m for m, _, fmt in COLUMNS if "ci_low" in fmt}
    return [(label, {m: pool_records(g, m, resamples=g[0]["bootstrap"] if m in shown else _UNBOOTSTRAPPED) for m in metrics})
            for label, g in conditions.items()]


def _markdown(header: list[str], body: list[list[str]]) -> list[str]:
    """A markdown table."""
    return ["| " + " | ".join(header) + " |", "|---" * len(header) + "|"] + ["| " + " | ".join(cells) + " |" for cells in body]


def _table(conditions: list[tuple[str, dict[str, Pooled]]], columns=COLUMNS) -> list[str]:
    header = ["condition"] + [name for _, name, _ in columns]
    return _markdown(header, [[label] + [fmt.format(p=pooled[m]) for m, _, fmt in columns] for label, pooled in conditions])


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
    every_seed = [r for r in read_leaderboard(board) if r["arbitrator"] == "qblend" and r["alpha"]]
    rows = [r for r in every_seed if copilot_seed(r) == 0]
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
        f"each pilot with its own Reddy copilot (training seed 0, the shipped one) under `qblend` at each α (α = 1: the pilot",
        f"alone), {_scope(rows)}.",
        "The best α of a pilot is the one with the best mean reward (Reddy's rule). Each value is the mean and its",
        "95% interval over the pooled episodes (rates: Wilson's; reward: the normal approximation).",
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
    over_seeds = sweep_tables(every_seed, SWEEP_METRICS, _markdown, _pilot_order)
    return text + (_over_seeds_intro("α sweep", every_seed) + over_seeds if over_seeds else [])


def _over_seeds_intro(what: str, rows: list[dict[str, str]]) -> list[str]:
    seeds = ", ".join(str(k) for k in sorted({copilot_seed(r) for r in rows}))
    return [
        "",
        f"### The {what} over the copilots' training seeds",
        "",
        f"The same conditions flown by each training seed of each copilot (`copilot.seed=k`, k = {seeds}), {_scope(rows)}.",
        "A cell is the mean ± standard deviation across the copilot seeds of each seed's mean, and their range (min to",
        "max): the spread between trained copilots ([docs/reddy.md](../docs/reddy.md#tables)).",
    ]


def _cross_section(board: Path) -> list[str]:
    """Reddy's Table 2: each copilot (at its arbitrator and α) × each pilot, success and crash rates."""
    every_seed = read_leaderboard(board)
    rows = [r for r in every_seed if copilot_seed(r) == 0]
    if not rows:
        return []

    groups = group_conditions(rows)
    names = dict(zip(groups, labels(list(groups))))

    def arbitration(key: tuple[str, str], row: dict[str, str]) -> str:
        return f"α {row['alpha']}" if row["arbitrator"] == "qblend" and row["alpha"] and not row["params"] else names[key]

    cells = {(g[0]["copilot"], arbitration(key, g[0]), g[0]["pilot"]): {m: pool(g, m) for m in ("success_rate", "crash_rate")}
             for key, g in groups.items()}
    copilots = sorted({(c, label) for c, label, _ in cells})
    pilots = sorted({p for _, _, p in cells}, key=_pilot_order)
    text = [
        "",
        "## Reddy et al.'s copilots: cross-evaluation (Reddy's Table 2)",
        "",
        f"From [`{board.name}`]({board.name}), written by `benchmarks/reddy_tables.py` ([docs/reddy.md](../docs/reddy.md#tables)):",
        f"each Reddy copilot (rows, training seed 0, at the α it was trained with) with each pilot flying (columns), {_scope(rows)}.",
        "Bold: the copilot trained with that pilot. Each value is the mean and its 95% interval over the pooled",
        "episodes (Wilson's).",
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
    over_seeds = cross_tables(every_seed, _markdown, _pilot_order)
    return text + (_over_seeds_intro("cross-evaluation", every_seed) + over_seeds if over_seeds else [])


def reddy_sections(out_dir: Path) -> dict[str, list[str]]:
    """The README's sections for Reddy's α sweep and cross-evaluation, by the CSV in `out_dir` each comes from (if there)."""
    sections = {QBLEND_BOARD: _qblend_section(out_dir / QBLEND_BOARD, out_dir), CROSS_BOARD: _cross_section(out_dir / CROSS_BOARD)}
    return {name: lines for name, lines in sections.items() if lines}


def _records_scope(records: Records) -> tuple[str, str]:
    """(episodes per condition and seed, the seeds) of the records."""
    episodes = sorted({str(r["last_n"] or r["episodes"]) for r in records}, key=int)
    seeds = sorted({str(r["seed"]) for r in records}, key=int)
    return " or ".join(episodes), ", ".join(seeds)


def _intro(links: str, episodes: str, seeds: str, reddy: bool) -> list[str]:
    return [
        "# Leaderboards",
        "",
        f"Generated by `blendbench-publish` from {links} (commit {git_commit()}): do not edit by hand.",
        f"Every condition of the tables by pilot: the shipped paper copilot (training seed 0), {episodes} episodes for each of the seeds"
        f" {seeds}." + (" Reddy et al.'s copilots come at the end." if reddy else ""),
        "Each value is the mean over all of a condition's episodes, computed from the per-episode records in",
        "[`lunarlander-episodes/`](lunarlander-episodes) (Parquet). Intervals are 95%: Wilson score intervals for rates, the",
        "percentile bootstrap of the pooled episodes for reward. The CSV has one row per condition and seed (key:",
        "`condition_id`), each with its own intervals and every metric's standard deviation. `hover over pad`: timeouts",
        "that end with the lander between the flags. Metrics are defined in [docs/concepts.md](../docs/concepts.md#metrics).",
    ]


def _pilot_tables(by_pilot: dict[str, dict[str, Records]], out_dir: Path, subtitle: str, task: Task = LANDER, level: str = "##") -> list[str]:
    """A table a pilot (`by_pilot`: pilot -> its conditions; its β plot above it, `<task>-<pilot>.png`), under `level` headings."""
    columns, text = _columns(task), []
    for pilot, conditions in by_pilot.items():
        pooled = _pooled(conditions, tuple(m for m, _, _ in columns))
        text += ["", f"{level} pilot = {pilot}", ""]
        by_name = dict(pooled)
        abeta = [(g[0]["beta"], by_name[label]) for label, g in conditions.items() if g[0]["arbitrator"] == "abeta"]
        if abeta and "bl" in by_name and "ai" in by_name:
            panels = PANELS if task.goal == PAD else tuple(p for p in PANELS if p[0] not in PAD_ONLY)
            png = plot_beta_sweep(pilot, abeta, by_name["bl"], by_name["ai"], out_dir / f"{task.name}-{pilot}.png", subtitle, panels)
            text += [f"![{pilot}: metrics against β]({png.name})", ""]
        text += _table(pooled, columns)
    return text


def task_boards(out_dir: Path) -> list[Path]:
    """The task boards in `out_dir` with per-episode records (`<task>-episodes/`), in `tasks.TASKS` order."""
    boards = [out_dir / f"{name}.csv" for name in TASKS]
    return [b for b in boards if any(store_path(b).glob("*.parquet"))]


def render(out_dir: Path) -> Path:
    """Write README.md, every task's paired CSV and the plots into `out_dir`, from the per-episode records of its task boards."""
    lander = out_dir / f"{LANDER.name}.csv"
    others = [b for b in task_boards(out_dir) if b != lander]
    records = read_store(store_path(lander))
    if records or not others:
        text = _lander_text(lander, records, out_dir)
    else:
        text = ["# Leaderboards", "", f"Generated by `blendbench-publish` (commit {git_commit()}): do not edit by hand."]
    for board in others:
        text += task_section(board, out_dir)
    readme = out_dir / "README.md"
    atomic_write(readme, lambda file: file.write("\n".join(text) + "\n"), mode="w")
    return readme


def _lander_text(board: Path, records: Records, out_dir: Path) -> list[str]:
    """The discrete lander's part of README.md, from its board's `records`; writes its paired CSV and plots."""
    by_pilot = {p: conditions for p in PILOTS if (conditions := conditions_of(records, p))}
    pilots = list(by_pilot)
    if not pilots:
        raise BlendbenchError(f"{store_path(board)} has no per-episode records of the paper copilot: run blendbench-publish without --render-only")
    main_records = [r for conditions in by_pilot.values() for g in conditions.values() for r in g]
    episodes, seeds = _records_scope(main_records)
    reddy = reddy_sections(out_dir)
    links = [f"[`{name}`]({name})" for name in (board.name, PAIRED_BOARD, *reddy)]
    text = _intro(", ".join(links[:-1]) + " and " + links[-1], episodes, seeds, bool(reddy))
    labels_of = {p: paper_labels(best_alpha(by_pilot[p])) for p in pilots}
    tested = {p: tested_labels(by_pilot[p], labels_of[p]) for p in pilots}
    rows = [row for p in pilots for row in paired_rows(p, by_pilot[p], tested[p])]
    write_paired(out_dir / PAIRED_BOARD, rows)
    text += h1_section(rows, pilots, PAIRED_BOARD)
    others = [p for p in pilots if tested[p] != labels_of[p]]
    text += task_paired_section([r for r in rows if r["pilot"] in others], others, PAIRED_BOARD, with_pad=True)
    text += _pilot_tables(by_pilot, out_dir, f"copilot=paper, {episodes} episodes × seeds {seeds}")
    text += copilot_section(records, copilot_seeds(records), labels_of, out_dir)
    if "laggy" in labels_of:
        text += anchor_section(conditions_of(records, "laggy", extra=ANCHOR_PILOT[1]), labels_of["laggy"])
    text += [line for lines in reddy.values() for line in lines]
    text += novice_section(out_dir)
    return text


def _main_copilot(records: Records) -> str:
    """The copilot most of a board's records flew with (the task's own; ties: the first by name)."""
    counts: dict[str, int] = {}
    for record in records:
        counts[record["copilot"]] = counts.get(record["copilot"], 0) + 1
    return min(counts, key=lambda name: (-counts[name], name))


def task_section(board: Path, out_dir: Path) -> list[str]:
    """Another task's part of README.md, from its board's records: its paired table and a table a pilot; writes `<task>-paired.csv`."""
    task, records = get_task(board.stem), read_store(store_path(board))
    copilot = _main_copilot(records)
    every_pilot = sorted({r["pilot"] for r in records}, key=_pilot_order)
    conditions = {p: chosen for p in every_pilot if (chosen := conditions_of(records, p, copilot))}
    pilots = list(conditions)
    episodes, seeds = _records_scope([r for g in conditions.values() for c in g.values() for r in c])
    paired = f"{task.name}-paired.csv"
    rows = [row for p in pilots for row in paired_rows(p, conditions[p], list(conditions[p]))]
    write_paired(out_dir / paired, rows)
    store = store_path(board).name
    text = [
        "",
        f"# {task.name}",
        "",
        f"`env={task.name}` ({task.action_space} actions, the goal: {'the pad' if task.goal == PAD else 'a target in the sky'}), from"
        f" [`{board.name}`]({board.name}) and [`{paired}`]({paired}); per-episode records in [`{store}/`]({store}).",
        f"The {copilot} copilot, {episodes} episodes for each of the seeds {seeds}. Each value is the mean over a condition's episodes",
        "and its 95% interval (Wilson's for rates, the percentile bootstrap of the pooled episodes for reward).",
    ]
    text += task_paired_section(rows, pilots, paired, with_pad=task.goal == PAD)
    text += ["", "## By pilot"]
    return text + _pilot_tables(conditions, out_dir, f"{task.name}, copilot={copilot}, {episodes} episodes × seeds {seeds}", task, "###")


@one_line_errors("blendbench-publish")
def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="blendbench-publish", description="Regenerate the published leaderboard, tables and plots.")
    parser.add_argument("--out", type=Path, default=Path("leaderboards"), help="folder of the task boards, <task>.csv (default: leaderboards)")
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--seeds", default="0,1,2", help="comma-separated seeds (default: 0,1,2)")
    parser.add_argument("--pilots", help=f"comma-separated pilots (default: those of {','.join(PILOTS)} that fly the task)")
    parser.add_argument("--copilot-seeds", default="0,1,2,3,4", help="the paper copilot's training seeds (default: 0,1,2,3,4)")
    parser.add_argument("--copilot-eval-seeds", help="the seeds the other copilot training seeds fly (default: --seeds)")
    parser.add_argument("--jobs", type=int, default=2, help="parallel joblib jobs (default: 2)")
    parser.add_argument("--env", default=LANDER.name, help=f"comma-separated tasks to sweep (default: {LANDER.name}; allowed: {', '.join(TASKS)})")
    parser.add_argument("--render-only", action="store_true", help="skip the sweeps; re-aggregate every task's tables and plots from the per-episode records")
    parser.add_argument("--restore-rows", action="store_true",
                        help="only give each board in --out the rows of the conditions its per-episode records hold and it lacks (a run killed between its two writes)")
    args = parser.parse_args(argv)
    if args.restore_rows:
        restore_boards(args.out)
        return
    tasks = [get_task(name) for name in args.env.split(",")]
    if not args.render_only:
        for task in tasks:
            _sweep_task(task, args)
    print(f"wrote {render(args.out)}")


def restore_boards(out_dir: Path) -> None:
    """Give each board in `out_dir` with per-episode records the rows they hold and it lacks (`restore_rows`), saying how many."""
    for board in sorted(out_dir.glob("*.csv")):
        if store_path(board).is_dir():
            print(f"{board}: {restore_rows(board)} row(s) restored from {store_path(board)}")


def task_pilots(task: Task) -> list[str]:
    """The published pilots that fly `task` (`Pilot.tasks`): all of them on the lander; optimal, noisy, laggy, noop, surrogate elsewhere."""
    from blendbench.pilots import pilot_registry

    return [p for p in PILOTS if pilot_registry.get(p).flies(task)]


def _sweep_task(task: Task, args: argparse.Namespace) -> None:
    board, pilots = args.out / f"{task.name}.csv", args.pilots.split(",") if args.pilots else task_pilots(task)
    if task != LANDER:
        run_task_sweep(board, task, args.episodes, args.seeds, pilots, args.jobs)
        return
    copilots = [int(k) for k in args.copilot_seeds.split(",")]
    run_sweeps(board, args.episodes, args.seeds, pilots, args.jobs, copilots, args.copilot_eval_seeds or args.seeds)
