"""Sweeps on Hydra's launchers, and a leaderboard that parallel jobs never corrupt."""

import csv
import multiprocessing as mp
import subprocess

from cli_helpers import run_cli

from blendbench.evaluation.condition import Condition, ConditionResult
from blendbench.evaluation.identity import CopilotProvenance, identify
from blendbench.results.leaderboard import upsert
from blendbench.provenance import git_commit
from blendbench.evaluation.metrics import METRICS, Summary


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def fake_result(beta, seed, reward):
    """A real ConditionResult with made-up numbers: this test is about the file, not the metrics."""
    summaries = {m: Summary(reward, 1.0, reward - 1, reward + 1) for m in METRICS}
    condition = Condition({"name": "lunarlander"}, {"name": "laggy", "base": "optimal"}, {"name": "abeta", "beta": beta}, seed=seed, episodes=10)
    copilot = CopilotProvenance("paper")
    return ConditionResult(condition, identify(condition, copilot), copilot, "abeta", {"beta": beta}, summaries, 0.1)


def _writer(path, worker):
    for round_ in range(5):
        # every worker writes its own rows, and all of them fight over one shared row
        upsert(path, [fake_result(0.05 * worker, round_, float(worker)), fake_result(0.99, 0, float(worker))])


def test_sixteen_processes_upserting_at_once_lose_no_row_and_duplicate_none(tmp_path):
    path = tmp_path / "board.csv"
    ctx = mp.get_context("spawn")
    workers = [ctx.Process(target=_writer, args=(path, w)) for w in range(16)]
    for w in workers:
        w.start()
    for w in workers:
        w.join(120)
        assert w.exitcode == 0
    board = rows(path)
    keys = [(float(r["beta"]), int(r["seed"])) for r in board]
    expected = {(round(0.05 * w, 6), s) for w in range(16) for s in range(5)} | {(0.99, 0)}
    assert len(keys) == len(set(keys)) and {(round(b, 6), s) for b, s in keys} == expected
    assert not list(tmp_path.glob(".board.csv.*.tmp"))


def test_eight_concurrent_joblib_jobs_write_eight_rows(tmp_path):
    betas = ",".join(f"{b / 10:.1f}" for b in range(1, 9))
    out = run_cli("-m", "hydra/launcher=joblib", "hydra.launcher.n_jobs=8", "+arbitrator=abeta", f"beta={betas}", "episodes=2", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    board = rows(tmp_path / "results" / "lunarlander.csv")
    assert sorted(r["beta"] for r in board) == [f"{b / 10:.1g}" for b in range(1, 9)]
    lines = out.stdout.splitlines()  # each job's table, and its leaderboard line, printed whole
    starts = [i for i, line in enumerate(lines) if line.startswith("env=lunarlander")]
    assert len(starts) == 8
    for i in starts:
        assert [set(lines[j]) == {"-"} for j in (i + 1, i + 3, i + 5)] == [True] * 3, lines[i:i + 7]
        assert lines[i + 2].startswith("condition") and lines[i + 4].startswith("abeta beta=")
        assert lines[i + 6].startswith("reward: mean") and lines[i + 7].startswith("episodes:") and lines[i + 8].startswith("leaderboard:")
    combined = [line for line in lines if line.startswith("#")]  # then the sweep's one table: every job's line
    assert [line.split("  ")[0] for line in combined] == [f"#{job} arbitrator=abeta arbitrator.beta={b / 10:.1g}" for job, b in enumerate(range(1, 9))]


def test_submitit_local_launcher_runs_a_sweep(tmp_path):
    out = run_cli("-m", "hydra/launcher=submitit_local", "+arbitrator=abeta", "beta=0.2,0.8", "episodes=1", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    assert sorted(r["beta"] for r in rows(tmp_path / "results" / "lunarlander.csv")) == ["0.2", "0.8"]


def test_the_commit_stamp_is_dirty_for_changed_code_or_configs_not_for_results(tmp_path):
    """A sweep rewrites leaderboards/ as it runs: that must not mark its own rows as made by uncommitted code."""

    def git(*args):
        subprocess.run(["git", *args], cwd=tmp_path, check=True, capture_output=True)

    def stamp():
        git_commit.cache_clear()  # it is asked once per process
        return git_commit(tmp_path / "pkg")

    for name in ("pkg/code.py", "conf/config.yaml", "leaderboards/lunarlander.csv"):
        (tmp_path / name).parent.mkdir(exist_ok=True)
        (tmp_path / name).write_text("v1\n")
    git("init", "-q")
    git("add", ".")
    git("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "-m", "v1")
    clean = stamp()
    assert len(clean) == 12 and not clean.endswith("-dirty")
    (tmp_path / "leaderboards/lunarlander.csv").write_text("v2\n")
    assert stamp() == clean
    for name in ("conf/config.yaml", "pkg/code.py"):
        (tmp_path / name).write_text("v2\n")
        assert stamp() == clean + "-dirty", name
        git("checkout", "--", name)
