"""How fast every command starts: each `--help` (median of 3 wall times, and which heavy libraries it imported),
and a one-episode condition's run, which is a 100-episode condition's start-up plus one episode.

    .venv/bin/python benchmarks/startup.py --label after [--out benchmarks/results/startup.json]
    git archive ec8dffd | tar -x -C /tmp/base && PYTHONPATH=/tmp/base .venv/bin/python benchmarks/startup.py --label before

Each command runs in a fresh process, as a user types it (its console script), from an empty temp folder; the
figures go into the JSON file under `--label`, beside the other labels' (the second line: another tree's code,
found first on PYTHONPATH, measured by the same interpreter).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

BIN = Path(sys.executable).parent
HEAVY = ("torch", "torchrl", "scipy", "pandas", "rerun", "matplotlib", "gymnasium", "pyarrow")
HELPS = [
    "blendbench --help",
    "blendbench-train --help",
    "blendbench-study --help",
    "blendbench-study run --help",
    "blendbench-study analyze --help",
    "blendbench-study clone --help",
    "blendbench-study streams --help",
    "blendbench-view --help",
    "blendbench-calibrate --help",
    "blendbench-physio-sim --help",
    "blendbench-publish --help",
]
ONE_EPISODE = "blendbench +arbitrator=bl episodes=1 lanes=1 bootstrap=100 progress=false leaderboard.write=false"
# the entry point run in this interpreter, then the heavy libraries it left in sys.modules (printed last, on stderr)
PROBE = """
import sys
from importlib.metadata import entry_points
sys.argv = {argv!r}
main = next(e for e in entry_points(group="console_scripts") if e.name == sys.argv[0]).load()
try:
    main()
except SystemExit:
    pass
print("HEAVY " + ",".join(m for m in {heavy!r} if m in sys.modules), file=sys.stderr)
"""


def wall_s(command: str, cwd: str) -> float:
    """Seconds one run of `command` (a console script and its arguments) takes."""
    program, *args = command.split()
    start = time.perf_counter()
    done = subprocess.run([str(BIN / program), *args], cwd=cwd, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"startup.py: `{command}` failed: {done.stderr.strip()[-300:]}")
    return time.perf_counter() - start


def heavy_imports(command: str, cwd: str) -> list[str]:
    """The heavy libraries (`HEAVY`) that `command` imports."""
    probe = PROBE.format(argv=command.split(), heavy=HEAVY)
    done = subprocess.run([sys.executable, "-c", probe], cwd=cwd, capture_output=True, text=True)
    line = [row for row in done.stderr.splitlines() if row.startswith("HEAVY ")][-1]
    return [name for name in line.removeprefix("HEAVY ").split(",") if name]


def measure(command: str, cwd: str, runs: int = 3) -> dict:
    times = [wall_s(command, cwd) for _ in range(runs)]
    return {"command": command, "median_s": round(statistics.median(times), 2), "runs_s": [round(t, 2) for t in times]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--label", required=True, help="what is measured (e.g. before, after): the figures' key in --out")
    parser.add_argument("--out", default="benchmarks/results/startup.json", help="the JSON file the figures are added to")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as cwd:
        helps = [{**measure(command, cwd), "imports": heavy_imports(command, cwd)} for command in HELPS]
        condition = measure(ONE_EPISODE, cwd)
    for row in [*helps, condition]:
        print(f"{row['median_s']:6.2f} s  {row['command']}  {' '.join(row.get('imports', []))}")
    import blendbench

    out = Path(args.out)
    results = json.loads(out.read_text()) if out.exists() else {}
    results[args.label] = {
        "code": str(Path(blendbench.__file__).parent),
        "machine": f"{platform.machine()}, {os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f} at the end",
        "python": platform.python_version(),
        "help": helps,
        "one_episode": condition,
    }
    out.write_text(json.dumps(results, indent=1) + "\n")


if __name__ == "__main__":
    main()
