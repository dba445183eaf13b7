"""The per-episode dataset: Apache Parquet files in `<leaderboard stem>-episodes/` beside the leaderboard.

Each run (each Hydra multirun job) writes one file of its records, named by the
hash of its conditions' ids: no lock is needed, and re-running the same
conditions replaces the same file atomically. Read back (`read_store`), a
condition's records come from the newest file that holds it, so a condition
re-run inside a different set of conditions replaces its older records too.
The files read with `pandas.read_parquet(folder)` and `pyarrow.dataset.dataset(folder)`.

Each file is checked against `SCHEMA` as it is read: a missing or mistyped
column, or an empty cell where every record has a value, is refused on one line
naming the file. A symlinked leaderboard's records go beside its target. The
records are written before the leaderboard's rows: a run killed between the two
leaves records without rows, which `restore_rows` (`blendbench-publish --restore-rows`) writes.
"""

from __future__ import annotations

import datetime as dt
import hashlib
import io
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.parquet as pq

from blendbench.files import atomic_write
from blendbench.errors import BlendbenchError
from blendbench.evaluation.condition import ConditionResult
from blendbench.results.leaderboard import KEY, read_leaderboard, summary_row, target_of, upsert_rows
from blendbench.results.records import RECORD, episode_records, summaries_of
from blendbench.files import remove_stale_temps

SCHEMA = pa.schema([(c.name, pa.type_for_alias(c.kind)) for c in RECORD])
NULLABLE = tuple(c.name for c in RECORD if c.nullable)  # empty where a condition has none; every other cell has a value


def store_path(leaderboard: str | Path) -> Path:
    """The per-episode folder of a leaderboard: `leaderboards/lunarlander.csv` -> `leaderboards/lunarlander-episodes/`.

    A symlinked leaderboard's folder is beside its target, where its rows go.
    """
    leaderboard = target_of(leaderboard)
    return leaderboard.with_name(f"{leaderboard.stem}-episodes")


def run_file(store: Path, results: Sequence[ConditionResult]) -> Path:
    """The file of a run: named by the hash of its conditions' ids, so re-running them replaces it."""
    ids = "\n".join(sorted(r.identity.condition_id for r in results))
    return store / f"run-{hashlib.sha256(ids.encode()).hexdigest()[:16]}.parquet"


def write_run(store: str | Path, results: Sequence[ConditionResult]) -> Path:
    """Write every episode of `results` as one Parquet file in `store` (made if missing); the file's path.

    Temp files that killed runs left in `store` (older than `files.STALE_TMP_S`) are removed first.
    """
    written = dt.datetime.now(dt.timezone.utc).isoformat(timespec="microseconds")
    records = [rec | {"written": written} for r in results for rec in episode_records(r)]
    table = pa.Table.from_pylist(records, schema=SCHEMA)
    buffer = io.BytesIO()
    pq.write_table(table, buffer)
    path = run_file(Path(store), results)
    remove_stale_temps(path.with_name("run-*.parquet"))
    atomic_write(path, lambda f: f.write(buffer.getvalue()))
    return path


def read_store(store: str | Path) -> list[dict[str, Any]]:
    """Every condition's records (the newest file's where it is in several), sorted by condition_id and episode."""
    store = Path(store)
    files = sorted(store.glob("*.parquet")) if store.is_dir() else []
    newest: dict[str, tuple[str, list[dict[str, Any]]]] = {}
    for path in files:
        for cid, records in _by_condition(_read_file(path).to_pylist()).items():
            if cid not in newest or records[0]["written"] > newest[cid][0]:
                newest[cid] = (records[0]["written"], records)
    return [rec for cid in sorted(newest) for rec in sorted(newest[cid][1], key=lambda r: r["episode"])]


def _read_file(path: Path) -> pa.Table:
    """A record file's `SCHEMA` columns (others ignored), refused on one line naming it unless each is there, typed and filled."""
    try:
        problem = _schema_problem(pq.read_schema(path))
        table = None if problem else pq.read_table(path, columns=SCHEMA.names)
    except (pa.ArrowException, OSError) as err:
        raise BlendbenchError(f"per-episode file {path} is unreadable ({type(err).__name__}): expected Parquet written by blendbench") from None
    problem = problem or _empty_cells(table)
    if problem:
        raise BlendbenchError(f"per-episode file {path} {problem}: not the records blendbench writes; move it aside")
    return table


def _schema_problem(schema: pa.Schema) -> str:
    """What keeps a file of `schema` from holding records: columns of `SCHEMA` missing or of another type ('' if none)."""
    missing = [name for name in SCHEMA.names if name not in schema.names]
    if missing:
        return f"lacks the columns {', '.join(missing)}"
    wrong = [f"{f.name} is {schema.field(f.name).type}, expected {f.type}" for f in SCHEMA if schema.field(f.name).type != f.type]
    return f"has mistyped columns: {', '.join(wrong)}" if wrong else ""


def _empty_cells(table: pa.Table) -> str:
    """The columns outside `NULLABLE` with an empty cell, as a problem ('' if none)."""
    empty = [name for name in SCHEMA.names if name not in NULLABLE and table.column(name).null_count]
    return f"has empty cells in the columns {', '.join(empty)}" if empty else ""


def _by_condition(records: Sequence[dict[str, Any]]) -> dict[str, list[dict[str, Any]]]:
    """`records` grouped by `condition_id`, each group in their order."""
    groups: dict[str, list[dict[str, Any]]] = {}
    for record in records:
        groups.setdefault(record["condition_id"], []).append(record)
    return groups


def restore_rows(board: str | Path) -> int:
    """Add to `board` the rows of the conditions its records hold and it lacks (a run killed between the two writes); how many.

    A restored row has the numbers its run wrote, the run's commit and version, and no `wall_s` (not recorded).
    """
    present = {row[KEY] for row in read_leaderboard(board)}
    rows = [summary_row(g[0], summaries_of(g, g[0]["seed"], g[0]["bootstrap"]), None, g[0]["commit"], g[0]["version"])
            for cid, g in _by_condition(read_store(store_path(board))).items() if cid not in present]
    if rows:
        upsert_rows(board, rows)
    return len(rows)
