"""`blendbench-publish`: run the published sweeps, then render the boards' README, paired CSVs and plots.

Only argparse, `tasks` and the pilot names load at start-up, so `--help` answers
at once; the sweeps (`reports.sweeps`) and the render (`reports.sections`), which
pull in numpy, scipy and matplotlib, load when they run.
"""

from __future__ import annotations

import argparse
import shlex
from pathlib import Path

from blendbench.errors import one_line_errors
from blendbench.reports.selection import PILOTS
from blendbench.tasks import LANDER, TASKS, get_task

EPILOG = f"""\
where it writes (into --out, default leaderboards/):
  <task>.csv              one row per condition and seed (the sweeps upsert into it)
  <task>-episodes/        every episode's record (Parquet); the tables are computed from these
  <task>-paired.csv       each condition against the pilot alone and the copilot alone, paired, Holm-corrected
  <task>-paired-copilots.csv   the same over the copilot's training seeds (where several flew), with their heterogeneity
  README.md, *.png        the tables, the paired verdicts and the plots, for every task board with records

how long it takes:
  the full run of the lander's board (its three sweeps, then the render) is about 28 minutes with --jobs 2 on two cores;
  --render-only of the published boards about 17 s (measured on two cores; longer when they are shared), a line per board.

examples:
  blendbench-publish                                  # the lander's sweeps, then every board's tables and plots
  blendbench-publish --render-only                    # only re-render leaderboards/ from its per-episode records
  blendbench-publish --out runs/mine --render-only    # the same for your own sweep's folder (blendbench leaderboard.path=runs/mine/lunarlander.csv)
  blendbench-publish --env lunarreacher --jobs 2      # another task's sweep (tasks: {', '.join(TASKS)})
  blendbench-publish --out DIR --restore-rows         # give a board the rows its records hold and it lacks (a run killed between its writes)
  blendbench-publish --rebuild-rows                   # rewrite every row from its records (after a change to how rows summarize them)
  blendbench-publish --check                          # fly one condition of each arbitrator of every board again: same bits?
  blendbench-publish --launcher submitit_slurm --launcher-args "hydra.launcher.partition=cpu hydra.launcher.timeout_min=30"

the sweeps refuse a checkout with uncommitted changes to the code or configs (its rows would name no commit that
made them); --allow-dirty runs them anyway, and their rows' commit ends in -dirty.
"""


def parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="blendbench-publish", formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EPILOG,
                                     description="Regenerate the published leaderboards: run the sweeps (Hydra multiruns of\n"
                                                 "blendbench), then render every task board's tables, paired comparisons and plots.")
    parser.add_argument("--out", type=Path, default=Path("leaderboards"), help="folder of the task boards, <task>.csv (default: leaderboards)")
    parser.add_argument("--episodes", type=int, default=100, help="episodes per condition and seed (default: 100)")
    parser.add_argument("--seeds", default="0,1,2", help="comma-separated evaluation seeds (default: 0,1,2)")
    parser.add_argument("--pilots", help=f"comma-separated pilots (default: those of {','.join(PILOTS)} that fly the task)")
    parser.add_argument("--copilot-seeds", default="0,1,2,3,4", help="the copilot's training seeds to sweep: 0 the full sweeps, the others the paper's conditions "
                                                                  "(another task: those its copilot has shipped) (default: 0,1,2,3,4)")
    parser.add_argument("--copilot-eval-seeds", help="the evaluation seeds the copilot's other training seeds fly (default: --seeds)")
    parser.add_argument("--jobs", type=int, default=2, help="parallel joblib jobs of each sweep (default: 2)")
    parser.add_argument("--launcher", default="joblib", help="the Hydra launcher of the sweeps: joblib (default), submitit_slurm, submitit_local, ray, ... (docs/scaling.md)")
    parser.add_argument("--launcher-args", default="", help='Hydra overrides for the launcher, in one quoted string: "hydra.launcher.partition=cpu hydra.launcher.timeout_min=30"')
    parser.add_argument("--allow-dirty", action="store_true", help="run the sweeps from a checkout with uncommitted changes (their rows say -dirty)")
    parser.add_argument("--env", default=LANDER.name, help=f"comma-separated tasks to sweep (default: {LANDER.name}; allowed: {', '.join(TASKS)})")
    parser.add_argument("--render-only", action="store_true", help="skip the sweeps; re-aggregate every task's tables and plots from the per-episode records")
    parser.add_argument("--restore-rows", action="store_true",
                        help="only give each board in --out the rows of the conditions its per-episode records hold and it lacks (a run killed between its two writes)")
    parser.add_argument("--rebuild-rows", action="store_true",
                        help="only rewrite every row of each board in --out from its per-episode records with this code (its commit and wall time kept)")
    parser.add_argument("--check", action="store_true",
                        help="only fly one condition of each arbitrator of every board in --out again with this code and compare its episodes with the records, bit for bit (exit 1 if any differs)")
    parser.add_argument("--check-episodes", type=int, default=5, help="episodes of each condition --check flies (default: 5)")
    return parser


@one_line_errors("blendbench-publish")
def main(argv: list[str] | None = None) -> None:
    args = parser().parse_args(argv)
    if args.restore_rows or args.rebuild_rows:
        restore_boards(args.out, rebuild=args.rebuild_rows)
        return
    if args.check:
        raise SystemExit(check_boards(args.out, args.check_episodes))
    tasks = [get_task(name) for name in args.env.split(",")]
    if not args.render_only:
        from blendbench.reports.sweeps import SweepPlan, sweep_task

        if not args.allow_dirty:
            refuse_dirty()
        plan = SweepPlan(args.episodes, args.seeds, args.jobs, [int(k) for k in args.copilot_seeds.split(",")], args.copilot_eval_seeds or args.seeds,
                         launcher_overrides(args.launcher, args.launcher_args, args.jobs))
        for task in tasks:
            sweep_task(args.out, task, args.pilots.split(",") if args.pilots else None, plan)
    from blendbench.reports.sections import render

    print(f"wrote {render(args.out)}")


def restore_boards(out_dir: Path, rebuild: bool = False) -> None:
    """Give each board in `out_dir` with per-episode records the rows they hold and it lacks (`restore_rows`), or rewrite
    every row from them (`rebuild_rows`), saying how many."""
    from blendbench.results.episode_store import boards_in, rebuild_rows, restore_rows, store_path

    for board in boards_in(out_dir):
        done = rebuild_rows(board) if rebuild else restore_rows(board)
        print(f"{board}: {done} row(s) {'rebuilt' if rebuild else 'restored'} from {store_path(board)}")


def launcher_overrides(launcher: str, extra: str, jobs: int) -> list[str]:
    """The Hydra overrides that pick the sweeps' launcher (joblib takes `jobs` workers)."""
    overrides = [f"hydra/launcher={launcher}", *shlex.split(extra)]
    return overrides + ([f"hydra.launcher.n_jobs={jobs}"] if launcher == "joblib" else [])


def refuse_dirty() -> None:
    """A one-line error when blendbench's code or configs differ from their commit: published rows name the commit that made them."""
    from blendbench.errors import BlendbenchError
    from blendbench.provenance import git_commit

    commit = git_commit()
    if commit.endswith("-dirty"):
        raise BlendbenchError(f"the checkout has uncommitted changes to blendbench's code or configs (commit {commit}): "
                              "commit them first, or pass --allow-dirty to try the sweeps anyway (their rows will say -dirty)")


def check_boards(out_dir: Path, episodes: int) -> int:
    """`--check`: every board in `out_dir` with records (the tasks', Reddy's, the novices'), one condition of each
    arbitrator flown again; 0 when all match."""
    from blendbench.reports.check import check_board, report
    from blendbench.results.episode_store import boards_in

    results = []
    for board in boards_in(out_dir):
        print(f"checking {board} ...", flush=True)
        results += check_board(board, episodes)
    print(report(results))
    return 0 if results and all(r.matches for r in results) else 1
