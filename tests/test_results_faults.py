"""The results files under faults (issue 28): exact integers, the records' schema, hand-edited boards, kills and full disks.

Each fault goes through the real command: `blendbench` (a refusal in its preflight costs no episode) or
`blendbench-publish`, on a tiny store flown once for the module.
"""

import csv
import os
import resource
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq
import pytest
from cli_helpers import run_cli

from blendbench.errors import BlendbenchError
from blendbench.results import leaderboard
from blendbench.results.episode_store import SCHEMA, read_records, read_store, store_path
from blendbench.results.leaderboard import read_leaderboard, summary_row
from blendbench.results.records import summaries_of
from blendbench.files import STALE_TMP_S
from test_sweeps import fake_result

NEVER_FLOWN = ("+arbitrator=bl", "episodes=1000000")  # a run that flew its episodes would time out the test
PUBLISH = str(Path(sys.executable).with_name("blendbench-publish"))
REPO = Path(__file__).resolve().parents[1]


def one_line_refusal(done, *words):
    assert done.returncode == 2 and done.stderr.count("\n") == 1, done.stderr
    for word in words:
        assert word in done.stderr, (word, done.stderr)


def publish(*args, cwd):
    return subprocess.run([PUBLISH, *args], capture_output=True, text=True, timeout=120, cwd=cwd)


@pytest.fixture(scope="module")
def flown(tmp_path_factory):
    """A folder with `results/lunarlander.csv` and its records: two conditions of two episodes, flown once."""
    folder = tmp_path_factory.mktemp("flown")
    done = run_cli("-m", "+arbitrator=bl,ai", "episodes=2", cwd=folder)
    assert done.returncode == 0, done.stderr
    return folder / "results"


def copy_of(flown, tmp_path) -> Path:
    shutil.copytree(flown, tmp_path / "results")
    return tmp_path / "results"


# -- item 1: integers exact in every file ----------------------------------------------------------------


def test_large_seeds_are_written_exactly_in_the_csv_and_the_parquet(tmp_path):
    done = run_cli("-m", "seed=1234567,2968811710", "+arbitrator=bl", "episodes=1", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    board = tmp_path / "results" / "lunarlander.csv"
    assert sorted(r["seed"] for r in read_leaderboard(board)) == ["1234567", "2968811710"]  # once 1.23457e+06 and 2.96881e+09
    assert "e+" not in board.read_text()
    assert sorted(r["seed"] for r in read_store(store_path(board))) == [1234567, 2968811710]


def test_whole_numbers_of_a_row_are_exact_and_its_floats_keep_six_digits():
    result = fake_result(0.1234567, 2**62 + 1, 1 / 3)
    result.params["window"] = 1234567  # an integer arbitrator parameter, in the `params` text
    row = leaderboard.result_row(result)
    assert row["seed"] == str(2**62 + 1) and row["episodes"] == "10"
    assert row["beta"] == "0.123457" and row["reward_mean"] == "0.333333" and row["params"] == "window=1234567"


def test_the_published_rows_come_back_byte_for_byte_from_their_records():
    """A sample of two published boards' rows (seeds 0-5, last_n 30 among them), rebuilt from their records by the code that writes rows now."""
    checked = 0
    for board in (REPO / "leaderboards" / "lunarlander.csv", REPO / "leaderboards" / "lunarlander-novice.csv"):
        rows = {row["condition_id"]: row for row in read_leaderboard(board)}
        by_condition = {}
        for record in read_records(store_path(board)).to_pylist():  # with the setting columns, as the rows have them
            by_condition.setdefault(record["condition_id"], []).append(record)
        for cid in sorted(set(by_condition) & set(rows))[::50]:
            g, row = by_condition[cid], rows[cid]
            again = summary_row(g[0], summaries_of(g, g[0]["seed"], g[0]["bootstrap"]), float(row["wall_s"]), row["commit"], row["version"])
            assert again == row, (board.name, cid)
            checked += 1
    assert checked >= 20  # 966 and 108 rows


# -- item 9: the records' schema ------------------------------------------------------------------------------


def rewrite(path: Path, change) -> None:
    """Rewrite a record file with `change(table)` applied (a damaged or foreign file)."""
    pq.write_table(change(pq.read_table(path)), path)


def without(name):
    return lambda table: table.drop_columns([name])


def emptied(name):
    return lambda table: table.set_column(table.schema.get_field_index(name), name, pa.nulls(len(table), SCHEMA.field(name).type))


def as_text(name):
    return lambda table: table.set_column(table.schema.get_field_index(name), name, table.column(name).cast(pa.string()))


def test_render_only_refuses_a_record_file_without_reward_at_once_naming_it(flown, tmp_path):
    boards = copy_of(flown, tmp_path)
    [bad, _] = sorted(store_path(boards / "lunarlander.csv").glob("*.parquet"))
    rewrite(bad, without("reward"))
    start = time.monotonic()
    done = publish("--out", str(boards), "--render-only", cwd=tmp_path)  # it once ran 28 s into a TypeError
    one_line_refusal(done, str(bad), "lacks the columns reward")
    assert time.monotonic() - start < 30 and not (boards / "README.md").exists()


@pytest.mark.parametrize("change, words", [
    (without("condition_id"), ["lacks the columns condition_id"]),  # once read as the id None
    (without("written"), ["lacks the columns written"]),  # beside a complete file: once a TypeError comparing dates
    (emptied("condition_id"), ["empty cells in the columns condition_id"]),
    (as_text("reward"), ["reward is string, expected double"]),
    (emptied("episode"), ["empty cells in the columns episode"]),
    (lambda table: table.drop_columns(["steps", "scored"]), ["lacks the columns scored, steps"]),
])
def test_the_store_names_the_file_off_the_schema_and_what_is_wrong(flown, tmp_path, change, words):
    store = store_path(copy_of(flown, tmp_path) / "lunarlander.csv")
    bad = sorted(store.glob("*.parquet"))[1]
    rewrite(bad, change)
    with pytest.raises(BlendbenchError) as err:
        read_store(store)
    assert str(bad) in str(err.value) and "\n" not in str(err.value)
    for word in words:
        assert word in str(err.value)


def test_extra_columns_are_ignored(flown, tmp_path):
    store = store_path(copy_of(flown, tmp_path) / "lunarlander.csv")
    before = read_store(store)
    rewrite(sorted(store.glob("*.parquet"))[0], lambda table: table.append_column("note", pa.array(["x"] * len(table))))
    assert read_store(store) == before


# -- item 11: hand-edited boards ------------------------------------------------------------------------------------


def test_duplicated_condition_ids_are_refused_with_their_lines_and_the_file_is_unchanged(tmp_path):
    board = tmp_path / "results" / "lunarlander.csv"
    leaderboard.upsert(board, [fake_result(b / 10, 0, 1.0) for b in range(1, 5)])
    lines = board.read_text().splitlines(keepends=True)
    lines.append(lines[2].replace(",1,", ",-50,", 1))  # line 3's condition again, with another reward
    board.write_text("".join(lines))
    before = board.read_bytes()
    done = run_cli(*NEVER_FLOWN, cwd=tmp_path, timeout=120)
    one_line_refusal(done, str(board), "lines 3, 6", "condition_id")
    assert board.read_bytes() == before and not store_path(board).exists()
    with pytest.raises(BlendbenchError, match="lines 3, 6"):
        leaderboard.upsert(board, [fake_result(0.9, 0, 1.0)])
    assert board.read_bytes() == before


def test_a_board_saved_with_a_byte_order_mark_is_read(flown, tmp_path):
    board = copy_of(flown, tmp_path) / "lunarlander.csv"
    rows = read_leaderboard(board)
    board.write_bytes(b"\xef\xbb\xbf" + board.read_bytes())
    saved = board.read_bytes()
    assert read_leaderboard(board) == rows
    done = publish("--out", str(board.parent), "--restore-rows", cwd=tmp_path)  # reads the board; writes it only if a row lacks
    assert done.returncode == 0 and f"{board}: 0 row(s) restored" in done.stdout, done.stderr
    assert board.read_bytes() == saved


# -- item 12: what kills leave ---------------------------------------------------------------------------------------


def test_a_run_removes_the_stale_temp_files_of_killed_parquet_writes_but_not_a_live_writers(tmp_path):
    store = tmp_path / "results" / "lunarlander-episodes"
    store.mkdir(parents=True)
    stale, live = store / ".run-0123456789abcdef.parquet.k1ll3d00.tmp", store / ".run-fedcba9876543210.parquet.wr1t1ng0.tmp"
    for tmp in (stale, live):
        tmp.write_bytes(b"PAR1 half a file")
    old = time.time() - STALE_TMP_S - 60
    os.utime(stale, (old, old))
    done = run_cli("+arbitrator=bl", "episodes=1", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert not stale.exists() and live.exists() and len(list(store.glob("run-*.parquet"))) == 1


def test_restore_rows_gives_back_the_rows_a_kill_between_the_two_writes_lost(flown, tmp_path):
    board = copy_of(flown, tmp_path) / "lunarlander.csv"
    before = read_leaderboard(board)
    board.write_text("".join(board.read_text().splitlines(keepends=True)[:2]))  # the second job's row never written
    done = publish("--out", str(board.parent), "--restore-rows", cwd=tmp_path)
    assert done.returncode == 0 and f"{board}: 1 row(s) restored" in done.stdout, done.stderr
    after = read_leaderboard(board)
    assert after[0] == before[0] and after[1] == before[1] | {"wall_s": ""}  # the same numbers; the wall clock was not recorded


# -- item 10: output paths checked up front; a full disk ------------------------------------------------------------------


@pytest.mark.parametrize("path, words", [
    ("a" * 300, ["its name is longer than the 241 bytes"]),
    ("a" * 245 + ".csv", ["its name is longer"]),  # a name the file system takes, but not with its temp file's 14 more bytes
    ("null", ["leaderboard.path=null is not allowed", "a file path"]),
])
def test_a_leaderboard_path_its_file_system_cannot_hold_is_refused_before_any_episode(tmp_path, path, words):
    done = run_cli(*NEVER_FLOWN, f"leaderboard.path={path}", cwd=tmp_path, timeout=120)
    one_line_refusal(done, "leaderboard.path", *words)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("path, words", [
    ("b" * 300 + "/board.csv", "a folder's name is longer"),
    ("x/" * 2100 + "board.csv", "the path is longer"),
    ("", "must be a file path"),
    (5, "must be a file path"),
])
def test_every_leaderboard_path_that_cannot_be_written_is_one_line(path, words):
    with pytest.raises(BlendbenchError, match=words) as err:
        leaderboard.check_path(path)
    assert "\n" not in str(err.value)


def limited_to(size):
    """A child's preexec: no file it writes may grow past `size` bytes (`ulimit -f`); Python ignores SIGXFSZ, so writes fail with EFBIG."""
    return lambda: resource.setrlimit(resource.RLIMIT_FSIZE, (size, size))


def run_limited(size, *args, cwd):
    env = {**os.environ, "SDL_VIDEODRIVER": "dummy"}
    env.pop("HYDRA_FULL_ERROR", None)
    command = [str(Path(sys.executable).with_name("blendbench")), *args, "progress=false", f"hydra.run.dir={cwd / 'outputs'}"]
    return subprocess.run(command, cwd=cwd, env=env, capture_output=True, text=True, timeout=300, preexec_fn=limited_to(size))


def test_a_full_disk_at_the_csv_write_is_one_line_the_old_board_survives_and_restore_rows_writes_the_row(tmp_path):
    board = tmp_path / "results" / "lunarlander.csv"
    leaderboard.upsert(board, [fake_result(b / 100, 0, 1.0) for b in range(1, 60)])  # bigger than a run's records
    before = board.read_bytes()
    done = run_limited(len(before) + 100, "+arbitrator=bl", "episodes=1", cwd=tmp_path)
    one_line_refusal(done, str(board), "File too large")
    assert board.read_bytes() == before and not list(board.parent.glob(".*.tmp"))
    # the records were written, the row was not: restore_rows writes it
    assert len(read_store(store_path(board))) == 1
    restored = publish("--out", str(board.parent), "--restore-rows", cwd=tmp_path)
    assert restored.returncode == 0 and "1 row(s) restored" in restored.stdout, restored.stderr
    assert [r["arbitrator"] for r in read_leaderboard(board)].count("bl") == 1


def test_a_full_disk_at_the_parquet_write_is_one_line_and_leaves_no_half_file(tmp_path):
    board = tmp_path / "results" / "lunarlander.csv"
    leaderboard.upsert(board, [fake_result(0.5, 0, 1.0)])
    before = board.read_bytes()
    done = run_limited(6000, "+arbitrator=bl", "episodes=1", cwd=tmp_path)  # Hydra's files fit, the records (about 10 kB) do not
    one_line_refusal(done, "lunarlander-episodes", "File too large")
    assert board.read_bytes() == before and os.listdir(store_path(board)) == []


def test_the_csv_of_a_board_has_no_byte_order_mark_and_one_header(tmp_path):
    board = tmp_path / "board.csv"
    leaderboard.upsert(board, [fake_result(0.5, 0, 1.0)])
    board.write_bytes(b"\xef\xbb\xbf" + board.read_bytes())
    leaderboard.upsert(board, [fake_result(0.6, 0, 1.0)])
    text = board.read_bytes()
    assert not text.startswith(b"\xef\xbb\xbf") and len(list(csv.DictReader(text.decode().splitlines()))) == 2
