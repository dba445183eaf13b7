"""`blendbench-publish`: run the published sweeps, then render the boards' README, paired CSVs and plots.

Only argparse, `tasks` and the pilot names load at start-up, so `--help` answers
at once; the sweeps (`reports.sweeps`) and the render (`reports.sections`), which
pull in numpy, scipy and matplotlib, load when they run.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from blendbench.errors import one_line_errors
from blendbench.reports.selection import PILOTS
from blendbench.tasks import LANDER, TASKS, get_task

EPILOG = f"""\
where it writes (into --out, default leaderboards/):
  <task>.csv              one row per condition and seed (the sweeps upsert into it)
  <task>-episodes/        every episode's record (Parquet); the tables are computed from these
  <task>-paired.csv       each condition against the pilot alone and the copilot alone, paired, Holm-corrected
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
"""


def parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="blendbench-publish", formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EPILOG,
                                     description="Regenerate the published leaderboards: run the sweeps (Hydra multiruns of\n"
                                                 "blendbench), then render every task board's tables, paired comparisons and plots.")
    parser.add_argument("--out", type=Path, default=Path("leaderboards"), help="folder of the task boards, <task>.csv (default: leaderboards)")
    parser.add_argument("--episodes", type=int, default=100, help="episodes per condition and seed (default: 100)")
    parser.add_argument("--seeds", default="0,1,2", help="comma-separated evaluation seeds (default: 0,1,2)")
    parser.add_argument("--pilots", help=f"comma-separated pilots (default: those of {','.join(PILOTS)} that fly the task)")
    parser.add_argument("--copilot-seeds", default="0,1,2,3,4", help="the paper copilot's training seeds (default: 0,1,2,3,4)")
    parser.add_argument("--copilot-eval-seeds", help="the evaluation seeds the copilot's other training seeds fly (default: --seeds)")
    parser.add_argument("--jobs", type=int, default=2, help="parallel joblib jobs of each sweep (default: 2)")
    parser.add_argument("--env", default=LANDER.name, help=f"comma-separated tasks to sweep (default: {LANDER.name}; allowed: {', '.join(TASKS)})")
    parser.add_argument("--render-only", action="store_true", help="skip the sweeps; re-aggregate every task's tables and plots from the per-episode records")
    parser.add_argument("--restore-rows", action="store_true",
                        help="only give each board in --out the rows of the conditions its per-episode records hold and it lacks (a run killed between its two writes)")
    return parser


@one_line_errors("blendbench-publish")
def main(argv: list[str] | None = None) -> None:
    args = parser().parse_args(argv)
    if args.restore_rows:
        restore_boards(args.out)
        return
    tasks = [get_task(name) for name in args.env.split(",")]
    if not args.render_only:
        from blendbench.reports.sweeps import SweepPlan, sweep_task

        plan = SweepPlan(args.episodes, args.seeds, args.jobs, [int(k) for k in args.copilot_seeds.split(",")], args.copilot_eval_seeds or args.seeds)
        for task in tasks:
            sweep_task(args.out, task, args.pilots.split(",") if args.pilots else None, plan)
    from blendbench.reports.sections import render

    print(f"wrote {render(args.out)}")


def restore_boards(out_dir: Path) -> None:
    """Give each board in `out_dir` with per-episode records the rows they hold and it lacks (`restore_rows`), saying how many."""
    from blendbench.results.episode_store import restore_rows, store_path

    for board in sorted(out_dir.glob("*.csv")):
        if store_path(board).is_dir():
            print(f"{board}: {restore_rows(board)} row(s) restored from {store_path(board)}")
