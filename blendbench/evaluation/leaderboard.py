"""The leaderboard CSV: one row per condition, upserted atomically under a file lock.

A condition is identified by `KEY_COLUMNS`; writing a result whose key is
already there replaces that row. The file is rewritten whole into a temporary
file beside it and moved into place, so a reader never sees half a file, and a
lock file (`<csv>.lock`) serialises parallel writers (Hydra multirun jobs).
"""

from __future__ import annotations

import csv
import os
from pathlib import Path

from filelock import FileLock

import blendbench
from blendbench.atomic import atomic_write
from blendbench.errors import BlendbenchError
from blendbench.evaluation.condition import ConditionResult
from blendbench.evaluation.metrics import METRICS
from blendbench.provenance import git_commit

KEY_COLUMNS = ("env", "pilot", "copilot", "arbitrator", "beta", "alpha", "params", "seed", "episodes", "last_n")
_REWARD = ("reward_mean", "reward_std", "reward_ci_low", "reward_ci_high")
_OTHERS = [m for m in METRICS if m != "reward"]
COLUMNS = (
    KEY_COLUMNS
    + _REWARD
    + tuple(_OTHERS)
    + tuple(f"{m}_{s}" for m in _OTHERS for s in ("std", "ci_low", "ci_high"))
    + ("wall_s", "version", "commit")
)


def _fmt(value) -> str:
    return f"{value:.6g}" if isinstance(value, (int, float)) else str(value)


def result_row(result: ConditionResult) -> dict[str, str]:
    s = result.summaries
    row = {
        "env": result.env,
        "pilot": result.pilot,
        "copilot": result.copilot,
        "arbitrator": result.arbitrator,
        "beta": _fmt(result.params["beta"]) if "beta" in result.params else "",
        "alpha": _fmt(result.params["alpha"]) if "alpha" in result.params else "",
        "params": " ".join(f"{k}={_fmt(v)}" for k, v in sorted(result.params.items()) if k not in ("beta", "alpha")),
        "seed": str(result.seed),
        "episodes": str(result.episodes),
        "last_n": "" if result.last_n is None else str(result.last_n),
        "reward_mean": _fmt(s["reward"].mean),
        "reward_std": _fmt(s["reward"].std),
        "reward_ci_low": _fmt(s["reward"].ci_low),
        "reward_ci_high": _fmt(s["reward"].ci_high),
        "wall_s": f"{result.wall_s:.2f}",
        "version": blendbench.__version__,
        "commit": git_commit(),
    }
    for m in _OTHERS:
        row[m] = _fmt(s[m].mean)
        row[f"{m}_std"] = _fmt(s[m].std)
        row[f"{m}_ci_low"] = _fmt(s[m].ci_low)
        row[f"{m}_ci_high"] = _fmt(s[m].ci_high)
    return row


def read_leaderboard(path: Path) -> list[dict[str, str]]:
    """The rows of a leaderboard CSV (none if it does not exist); a malformed file is an error."""
    if not path.exists():
        return []
    with path.open(newline="") as f:
        reader = csv.DictReader(f)
        missing = set(KEY_COLUMNS) - set(reader.fieldnames or ())
        if missing:
            raise BlendbenchError(f"leaderboard {path} is not a blendbench leaderboard: it lacks the columns {sorted(missing)}")
        return list(reader)


def upsert(path: str | os.PathLike, results: list[ConditionResult]) -> Path:
    """Add or replace the rows of `results` in the CSV at `path` (its folders are made)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    new_rows = [result_row(r) for r in results]
    with FileLock(f"{path}.lock", timeout=120):
        rows = read_leaderboard(path)
        new_keys = {tuple(r[k] for k in KEY_COLUMNS) for r in new_rows}
        rows = [r for r in rows if tuple(r.get(k, "") for k in KEY_COLUMNS) not in new_keys] + new_rows
        rows.sort(key=lambda r: tuple(r.get(k, "") for k in KEY_COLUMNS))
        extra = sorted({c for r in rows for c in r} - set(COLUMNS))

        def write(f) -> None:
            writer = csv.DictWriter(f, fieldnames=list(COLUMNS) + extra, restval="")
            writer.writeheader()
            writer.writerows(rows)

        atomic_write(path, write, mode="w")
    return path
