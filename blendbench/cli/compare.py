"""`blendbench-compare DIR`: compare every condition of your own sweep, paired, and write DIR/report.html.

Only argparse loads at start-up, so `--help` answers at once; the work is
`blendbench.reports.compare`.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from blendbench.errors import one_line_errors

EPILOG = """\
what it reads: DIR's task boards (<task>.csv) and their per-episode records (<task>-episodes/), as a sweep writes them
  with leaderboard.path=DIR/<task>.csv.
what it writes into DIR: report.html (every table, the paired verdicts and the plots inlined: it opens without a
  network), and, as blendbench-publish --out DIR --render-only does, <task>-paired.csv and the plots. README.md is not touched.
statistics: the published tables' own. Reward: Wilcoxon signed-rank with a paired bootstrap interval; rates: McNemar
  exact with Newcombe's interval; Holm's correction within each pilot × metric family.

examples:
  blendbench -m +arbitrator=bl,ai,abeta beta=0.5 pilot=laggy episodes=50 leaderboard.path=runs/mine/lunarlander.csv
  blendbench-compare runs/mine                                # every condition against bl and ai
  blendbench-compare runs/mine --baseline "abeta beta=0.5"    # every condition against Aβ at 0.5
  blendbench-compare runs/mine --baseline bl --baseline ida   # against two conditions of your own
"""


def parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="blendbench-compare", formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EPILOG,
                                     description="The paired comparisons of every condition in a folder of records, against the pilot\n"
                                                 "alone (bl) and the copilot alone (ai) or the baselines you name; printed, and as DIR/report.html.")
    parser.add_argument("dir", type=Path, metavar="DIR", help="the folder of your sweep's boards (its leaderboard.path's folder)")
    parser.add_argument("--baseline", action="append", metavar="LABEL",
                        help="a condition's label as the tables show it (`bl`, `abeta beta=0.5`, `ida margin=0.5`); repeat for several (default: bl and ai)")
    return parser


@one_line_errors("blendbench-compare")
def main(argv: list[str] | None = None) -> None:
    args = parser().parse_args(argv)
    from blendbench.reports.comparisons import BASELINES
    from blendbench.reports.compare import compare

    paired, report = compare(args.dir, tuple(args.baseline) if args.baseline else BASELINES)
    print("\n".join(paired) if paired else f"no two conditions of {args.dir} could be paired with the baselines")
    print(f"wrote {report}")
