"""The leaderboard CSV: one row per condition, keyed on its `condition_id`, upserted atomically under a file lock.

Writing a result whose `condition_id` is already there replaces that row; any
other result is a new row (`identity.py`: two runs that differ in any setting
never replace each other). The file is rewritten whole into a temporary file
beside it and moved into place, so a reader never sees half a file, and a lock
file (`<csv>.lock`) serialises parallel writers (Hydra multirun jobs). A
symlinked leaderboard is written through to its target, locked there.

The file is read strictly: a line that is not one CSV record of the header's
columns, or a second row of one `condition_id`, is refused with its line numbers,
and the file is left as it was. A byte order mark (as spreadsheet programs save)
is read past. Numbers are written as `%.6g`, whole numbers (seeds, counts) exactly.
"""

from __future__ import annotations

import csv
import io
import os
from collections.abc import Mapping
from pathlib import Path

from filelock import FileLock, Timeout

import blendbench
from blendbench.files import atomic_write, check_name_lengths
from blendbench.errors import BlendbenchError
from blendbench.evaluation.condition import ConditionResult
from blendbench.evaluation.metrics import METRICS, Summary
from blendbench.results.records import IDENTITY_COLUMNS, identity_columns
from blendbench.results.setting_columns import SECTIONS, setting_columns
from blendbench.provenance import git_commit

KEY = "condition_id"
LOCK_TIMEOUT_S = 120
_REWARD = ("reward_mean", "reward_std", "reward_ci_low", "reward_ci_high")
_OTHERS = [m for m in METRICS if m != "reward"]
COLUMNS = (
    IDENTITY_COLUMNS
    + _REWARD
    + tuple(_OTHERS)
    + tuple(f"{m}_{s}" for m in _OTHERS for s in ("std", "ci_low", "ci_high"))
    + ("wall_s", "version", "commit")
)


def _fmt(value) -> str:
    """A cell: a float to 6 significant digits, anything else (an int, a text) exactly; None is empty."""
    if value is None:
        return ""
    return f"{value:.6g}" if isinstance(value, float) else str(value)


def summary_row(identity: Mapping, summaries: Mapping[str, Summary], wall_s: float | None, commit: str, version: str) -> dict[str, str]:
    """A leaderboard row from a condition's identity columns (and its setting columns where `identity` has them) and
    summaries (`wall_s` None: not known, left empty)."""
    row = {k: _fmt(identity[k]) for k in IDENTITY_COLUMNS}
    row |= {k: _fmt(v) for k, v in identity.items() if "." in k and k.split(".", 1)[0] in SECTIONS}
    s = summaries
    row |= {"reward_mean": _fmt(s["reward"].mean), "reward_std": _fmt(s["reward"].std),
            "reward_ci_low": _fmt(s["reward"].ci_low), "reward_ci_high": _fmt(s["reward"].ci_high)}
    for m in _OTHERS:
        row |= {m: _fmt(s[m].mean), f"{m}_std": _fmt(s[m].std), f"{m}_ci_low": _fmt(s[m].ci_low), f"{m}_ci_high": _fmt(s[m].ci_high)}
    return row | {"wall_s": "" if wall_s is None else f"{wall_s:.2f}", "version": version, "commit": commit}


def result_row(result: ConditionResult) -> dict[str, str]:
    """A result's row, with a column per setting (`setting_columns`, written after the fixed `COLUMNS`)."""
    identity = identity_columns(result) | setting_columns(result.condition, result.provenance)
    return summary_row(identity, result.summaries, result.wall_s, git_commit(), blendbench.__version__)


def _parse(path: Path, text: str) -> list[dict[str, str]]:
    """The rows of a leaderboard's text, each physical line parsed alone: any line that is not one record is refused."""
    lines = text.splitlines()
    if not lines:
        return []
    header = next(csv.reader([lines[0]], strict=True))
    missing = [c for c in (KEY, "pilot", "arbitrator", "seed") if c not in header]
    if missing:
        raise BlendbenchError(f"leaderboard {path} is not a blendbench leaderboard of this version: line 1 lacks the columns {missing} (an older file: move it aside and re-run)")
    rows = []
    for number, line in enumerate(lines[1:], start=2):
        try:
            cells = list(csv.reader([line], strict=True))
        except csv.Error as err:
            raise BlendbenchError(f"leaderboard {path} line {number} is malformed ({err}): fix or remove that line; the file is unchanged") from None
        if len(cells) != 1 or len(cells[0]) != len(header):
            found = len(cells[0]) if len(cells) == 1 else "no"
            raise BlendbenchError(f"leaderboard {path} line {number} has {found} fields, expected {len(header)}: fix or remove that line; the file is unchanged")
        rows.append(dict(zip(header, cells[0])))
    _refuse_duplicates(path, rows)
    return rows


def _refuse_duplicates(path: Path, rows: list[dict[str, str]]) -> None:
    """A `condition_id` on two rows (a hand edit) is refused with their line numbers (row i is on line i + 2)."""
    lines: dict[str, list[int]] = {}
    for number, row in enumerate(rows, start=2):
        lines.setdefault(row[KEY], []).append(number)
    for key, numbers in lines.items():
        if len(numbers) > 1:
            raise BlendbenchError(f"leaderboard {path} lines {', '.join(map(str, numbers))} have the same {KEY} {key}: "
                                  "a condition has one row; keep one of them; the file is unchanged")


def read_leaderboard(path: str | os.PathLike) -> list[dict[str, str]]:
    """The rows of a leaderboard CSV (none if it does not exist); a malformed line is an error naming it."""
    path = Path(path)
    if not path.exists():
        return []
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as err:
        raise BlendbenchError(f"leaderboard {path} is unreadable ({type(err).__name__}: {err})") from None
    return _parse(path, text)


def check_path(value: object) -> None:
    """Refuse, on one line, a `leaderboard.path` that is not a file path, or whose files' names its file system cannot hold."""
    if not isinstance(value, str) or not value.strip():
        raise BlendbenchError(f"leaderboard.path={'null' if value is None else value} is not allowed: "
                              "leaderboard.path must be a file path, e.g. leaderboard.path=leaderboards/lunarlander.csv")
    check_name_lengths(value, "leaderboard.path")


def target_of(path: str | os.PathLike) -> Path:
    """Where writing `path` lands: a symlink's final target (so the link survives), else the path itself."""
    return Path(os.path.realpath(path))


def _render(rows: list[dict[str, str]]) -> str:
    extra = sorted({c for r in rows for c in r} - set(COLUMNS))
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=list(COLUMNS) + extra, restval="", lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    return out.getvalue()


def upsert_rows(path: str | os.PathLike, new_rows: list[dict[str, str]]) -> Path:
    """Add or replace `new_rows` (by `condition_id`) in the CSV at `path`, through a symlink to its target; that target."""
    target = target_of(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    lock = FileLock(f"{target}.lock", timeout=LOCK_TIMEOUT_S)
    try:
        with lock:
            rows = read_leaderboard(target)
            new_keys = {r[KEY] for r in new_rows}
            rows = [r for r in rows if r.get(KEY) not in new_keys] + new_rows
            rows.sort(key=lambda r: (r.get("condition", ""), r.get("seed", ""), r.get(KEY, "")))
            text = _render(rows)
            atomic_write(target, lambda f: f.write(text), mode="w")
    except Timeout:
        raise BlendbenchError(
            f"leaderboard {target} is locked: {lock.lock_file} was held by another writer for over {LOCK_TIMEOUT_S} s; "
            "wait for it, or remove the lock file if no blendbench is running"
        ) from None
    return target


def upsert(path: str | os.PathLike, results: list[ConditionResult]) -> Path:
    """Add or replace the rows of `results` in the CSV at `path` (its folders are made); the file written."""
    return upsert_rows(path, [result_row(r) for r in results])
