"""The combined table a `blendbench -m` sweep prints once its launcher returns (blendbench/cli/sweep_table.py)."""

import re

from cli_helpers import run_cli
from omegaconf import OmegaConf

from blendbench.cli.sweep_table import SweepTable

ROW = re.compile(r"^(#\d+ \S.*?)\s{2,}(-?\d.*)$")  # a combined table's line: its name, then its cells


def combined(stdout):
    """The combined table's lines (name -> cells) and the lines after the table, from a sweep's output."""
    lines = stdout[stdout.index("\nsweep "):].splitlines()[1:]
    rows = dict(ROW.match(line).groups() for line in lines if ROW.match(line))
    return rows, lines[lines.index(next(line for line in lines if line.startswith("reward: mean"))) + 1:]


def job_cells(stdout, name):
    """The cells of the line `name` in the jobs' own tables (each job prints one before the combined one)."""
    own = stdout[:stdout.index("\nsweep ")]
    return [re.split(r"\s{2,}", line, maxsplit=1)[1] for line in own.splitlines() if line.startswith(name + " ")]


def test_a_basic_sweep_prints_one_table_of_every_job_with_the_jobs_own_cells(tmp_path):
    out = run_cli("-m", "+arbitrator=abeta", "beta=0.3,0.7", "seed=0,1", "episodes=2", "lanes=1", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    rows, after = combined(out.stdout)
    assert list(rows) == [f"#{job} arbitrator=abeta arbitrator.beta={beta} seed={seed}"
                          for job, (beta, seed) in enumerate([(0.3, 0), (0.3, 1), (0.7, 0), (0.7, 1)])]
    assert len(set(rows.values())) == 4  # four conditions, four lines of their own numbers
    for beta in ("0.3", "0.7"):  # the same cells as the jobs' own tables, in job order
        assert job_cells(out.stdout, f"abeta beta={beta}") == [rows[n] for n in rows if f"beta={beta}" in n]
    assert after == [("leaderboard: results/lunarlander.csv; episode records: results/lunarlander-episodes; "
                      "paired comparisons: blendbench-compare results")]
    assert "shared: arbitrator=abeta copilot=paper env=lunarlander episodes=2 pilot=laggy" in out.stdout


def test_a_joblib_sweep_names_its_refused_job_and_ends_with_status_2(tmp_path):
    out = run_cli("-m", "hydra/launcher=joblib", "hydra.launcher.n_jobs=2", "+arbitrator=bl", "copilot.checkpoint=missing.pt,null",
                  "episodes=2", "leaderboard.path=mine/board.csv", cwd=tmp_path)
    assert out.returncode == 2, out.stderr
    assert out.stderr.strip().splitlines() == ["blendbench: error: 1 of 2 job(s) gave no row (#0): see the table's last lines"]
    rows, after = combined(out.stdout)
    assert list(rows) == ["#1 arbitrator=bl"]
    assert after == ["#0 gave no row: refused: copilot checkpoint missing.pt not found: expected a .pt file written by blendbench-train",
                     "leaderboard: mine/board.csv; episode records: mine/board-episodes; paired comparisons: blendbench-compare mine"]


def test_a_sweep_whose_job_folders_are_elsewhere_says_so_in_one_line(tmp_path, capfd):
    (tmp_path / "multirun.yaml").write_text("{}")  # what the launching machine holds of a cluster's sweep
    config = OmegaConf.create({"hydra": {"sweep": {"dir": str(tmp_path)}, "launcher": {"_target_": "hydra_plugins.x.SlurmLauncher"}}})
    SweepTable().on_multirun_end(config)
    assert capfd.readouterr().out == f"sweep: no job folder under {tmp_path} on this machine (SlurmLauncher: the jobs ran elsewhere), so no combined table\n"
