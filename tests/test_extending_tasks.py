"""docs/adding-a-task.md, run as written: a package that is not blendbench adds a task (a module, its env config,
its copilot) and the real `blendbench` command flies it."""

import csv

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from blendbench import tasks
from blendbench.envs import register_envs
from blendbench.envs.landers import make_lander
from blendbench.pilots import make_pilot
from cli_helpers import run_cli
from extending_helpers import code_block, write_package

DOC = "adding-a-task.md"
TASK = "lunarreacher_wide"


@pytest.fixture
def outside_package(tmp_path):
    """The doc's module and its entry point, laid out as pip leaves a package (a .dist-info), and its config folder."""
    site = tmp_path / "site"
    write_package(site, DOC, "my_tasks", "class WideReacher", "blendbench.tasks")
    for group, containing in (("env", "id: my_tasks/WideReacher-v0"), ("copilot", "- reacher")):
        (tmp_path / "my_conf" / group).mkdir(parents=True)
        (tmp_path / "my_conf" / group / f"{TASK}.yaml").write_text(code_block(DOC, "yaml", containing))
    return site


def board(tmp_path):
    with open(tmp_path / "results" / f"{TASK}.csv", newline="") as f:
        return list(csv.DictReader(f))


def test_an_outside_task_runs_from_the_command_line(tmp_path, outside_package):
    env = {"PYTHONPATH": str(outside_package)}
    conf = ["--config-dir", str(tmp_path / "my_conf"), f"env={TASK}"]
    out = run_cli(*conf, "+arbitrator=abeta", "beta=0.5", "pilot=noisy", "episodes=3", cwd=tmp_path, env_extra=env)
    assert out.returncode == 0, out.stderr
    assert f"env={TASK}" in out.stdout and "abeta beta=0.5" in out.stdout and "reward mean ± sd [95% CI]" in out.stdout
    [row] = board(tmp_path)
    assert (row["env"], row["pilot"], row["copilot"], row["arbitrator"], row["beta"]) == (TASK, "noisy", "reacher", "abeta", "0.5")
    assert row["episodes"] == "3" and 0.0 < float(row["copilot_share"]) < 1.0
    assert (tmp_path / "results" / f"{TASK}-episodes").is_dir()
    out = run_cli(*conf, "+arbitrator=ida", "episodes=1", cwd=tmp_path, env_extra=env)  # a target has no finite set of goals
    assert out.returncode == 2 and "needs a finite set of candidate goals" in out.stderr and len(out.stderr.strip().splitlines()) == 1
    out = run_cli(*conf, "episodes=1", cwd=tmp_path, env_extra=env)  # no comparison of its own: one line
    assert out.returncode == 2 and f"env={TASK} has no default comparison" in out.stderr


@pytest.fixture
def outside_task(outside_package, monkeypatch):
    """The doc's task, loaded in this process by its entry point; forgotten afterwards."""
    monkeypatch.syspath_prepend(str(outside_package))
    assert TASK not in tasks.TASKS and TASK in tasks.external_task_names()
    yield tasks.get_task(TASK)
    tasks.TASKS.pop(TASK)


def test_the_outside_task_is_found_by_its_entry_point_and_passes_gymnasiums_check(outside_task):
    assert outside_task.lander_class.__name__ == "WideReacher" and outside_task.metrics == tasks.TASKS["lunarreacher"].metrics
    register_envs()
    check_env(gymnasium.make(outside_task.lander_id).unwrapped, skip_render_check=True)
    lander = make_lander(outside_task)
    targets = np.array([lander.reset(seed=seed)[0][8] for seed in range(200)])
    assert (np.abs(targets) < 0.5).any()  # the centre of the sky, which the reacher's side quarters never reach
    assert make_pilot("optimal", outside_task).act(lander.reset(seed=0)[0]) in range(6)  # the optimal pilot flies it
