"""The leaderboard file: strict reading, symlinks written through, outputs checked before the first episode, atomic writes."""

import os
import stat

import pytest
from cli_helpers import run_cli
from filelock import FileLock

from blendbench.files import atomic_write
from blendbench.errors import BlendbenchError
from blendbench.results import leaderboard
from test_sweeps import fake_result

NEVER_FLOWN = ("+arbitrator=bl", "episodes=1000000")  # a run that flew its episodes would time out the test


def test_a_malformed_line_is_refused_with_its_number_and_the_file_is_unchanged(tmp_path):
    board = tmp_path / "results" / "lunarlander.csv"
    leaderboard.upsert(board, [fake_result(b / 10, 0, 1.0) for b in range(1, 5)])
    lines = board.read_bytes().splitlines(keepends=True)
    lines.insert(2, b'junk,"unterminated quote\n')
    board.write_bytes(b"".join(lines))
    before = board.read_bytes()
    out = run_cli(*NEVER_FLOWN, cwd=tmp_path, timeout=120)
    assert out.returncode == 2 and out.stderr.count("\n") == 1, out.stderr
    assert "line 3" in out.stderr and str(board) in out.stderr
    assert board.read_bytes() == before and not (tmp_path / "results" / "lunarlander-episodes").exists()


def test_a_symlinked_leaderboard_stays_a_link_and_its_target_gets_the_rows_and_the_records_beside_it(tmp_path):
    target = tmp_path / "shared" / "board.csv"
    link = tmp_path / "results" / "lunarlander.csv"
    link.parent.mkdir()
    target.parent.mkdir()
    link.symlink_to(target)
    out = run_cli("+arbitrator=bl", "episodes=1", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    assert link.is_symlink() and os.readlink(link) == str(target)
    assert len(leaderboard.read_leaderboard(target)) == 1
    assert f"written to {target}" in out.stdout
    assert len(list((tmp_path / "shared" / "board-episodes").glob("run-*.parquet"))) == 1  # issue 28: not beside the link
    assert not (tmp_path / "results" / "lunarlander-episodes").exists()


@pytest.mark.parametrize("where", ["folder", "under_a_file", "read_only"])
def test_an_unwritable_leaderboard_is_refused_before_any_episode(tmp_path, where):
    if where == "folder":
        path = tmp_path / "board.csv"
        path.mkdir()
    elif where == "under_a_file":
        (tmp_path / "file").write_text("x")
        path = tmp_path / "file" / "board.csv"
    else:
        if os.geteuid() == 0:
            pytest.skip("root writes anywhere")
        locked = tmp_path / "locked"
        locked.mkdir()
        locked.chmod(stat.S_IRUSR | stat.S_IXUSR)
        path = locked / "board.csv"
    out = run_cli(*NEVER_FLOWN, f"leaderboard.path={path}", cwd=tmp_path, timeout=120)
    assert out.returncode == 2 and out.stderr.count("\n") == 1, out.stderr
    assert "board.csv" in out.stderr and "cannot be" in out.stderr


def test_a_lock_held_too_long_is_one_line(tmp_path, monkeypatch):
    board = tmp_path / "board.csv"
    monkeypatch.setattr(leaderboard, "LOCK_TIMEOUT_S", 0.2)
    with FileLock(f"{board}.lock"):
        with pytest.raises(BlendbenchError, match="is locked") as err:
            leaderboard.upsert(board, [fake_result(0.5, 0, 1.0)])
    assert "\n" not in str(err.value) and not board.exists()


def test_atomic_write_honours_the_umask_and_fsyncs_file_and_folder(tmp_path, monkeypatch):
    synced = []
    real_fsync = os.fsync
    monkeypatch.setattr(os, "fsync", lambda fd: (synced.append(stat.S_ISDIR(os.fstat(fd).st_mode)), real_fsync(fd)))
    old = os.umask(0o027)
    try:
        atomic_write(tmp_path / "a.txt", lambda f: f.write("hello"), mode="w")
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "a.txt").stat().st_mode) == 0o640
    assert synced == [False, True]  # the file, then its folder
