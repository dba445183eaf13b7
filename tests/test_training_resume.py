"""Training quality of life: resuming from a checkpoint, the new settings, ε schedules, one-line errors."""

import json

import pytest
import torch

from blendbench.copilots.ddqn.train import epsilon, train_copilot
from blendbench.copilots.ddqn.settings import TrainSettings
from blendbench.copilots.ddqn.state import state_path
from blendbench.errors import BlendbenchError
from cli_helpers import run_cli
from training_helpers import csv_rows as rows, tiny_settings

FIRST_RUN = 640  # env steps of the run that is resumed: 10 batches


def adam_steps(path):
    state = torch.load(state_path(path), weights_only=True)
    return {int(s["step"]) for s in state["optimizer"]["state"].values()}


def test_resume_restores_weights_optimizer_and_log_and_continues(tmp_path):
    first = tmp_path / "first.pt"
    done = train_copilot(tiny_settings(max_env_steps=FIRST_RUN), out=first, command="first", save_training_state=True)
    [updates] = adam_steps(first)
    assert updates == 16 * (done.env_steps // 64 - 1)  # 16 per batch, none after the last

    # a cap already reached: one batch is flown with the restored weights, then it stops before updating
    again = train_copilot(tiny_settings(max_env_steps=done.env_steps), out=tmp_path / "again.pt", resume=first, save_training_state=True)
    assert all(torch.equal(again.state_dict[k], done.state_dict[k]) for k in done.state_dict)
    assert again.returns[: done.episodes] == done.returns and adam_steps(tmp_path / "again.pt") == {updates}

    longer = train_copilot(tiny_settings(max_env_steps=done.env_steps + 320), out=tmp_path / "longer.pt", resume=first, save_training_state=True)
    assert longer.env_steps == done.env_steps + 320 and longer.episodes >= done.episodes
    meta = json.loads((tmp_path / "longer.json").read_text())
    assert meta["resumed_from"] == str(first) and meta["earlier_commands"] == ["first"]
    assert adam_steps(tmp_path / "longer.pt") == {updates + 16 * 4}  # 5 new batches, the last one not trained on
    log = rows(tmp_path / "longer.csv")
    assert [r["return"] for r in log[: done.episodes]] == [r["return"] for r in rows(tmp_path / "first.csv")]
    resumed = log[done.episodes]  # ε goes on from the episodes already flown, it does not restart at 1
    paper = TrainSettings.defaults()
    assert epsilon(paper, int(resumed["episode"]) - 1) - 1e-4 <= float(resumed["epsilon"]) <= epsilon(paper, done.episodes) + 1e-4


def test_resume_refuses_a_missing_state_or_another_network_in_one_line(tmp_path):
    with pytest.raises(BlendbenchError, match="is not there") as error:
        train_copilot(tiny_settings(max_env_steps=FIRST_RUN), resume=tmp_path / "nowhere.pt")
    assert "\n" not in str(error.value)
    train_copilot(tiny_settings(max_env_steps=64), out=tmp_path / "paper.pt", save_training_state=True)
    with pytest.raises(BlendbenchError, match=r"layers \[7, 32, 64, 32, 16, 6\]: this run's are \[9, 32, 64, 32, 16, 6\]"):
        train_copilot(tiny_settings(flat=False), view="full", resume=tmp_path / "paper.pt")


def test_blendbench_train_resume_continues_the_run(tmp_path):
    first = run_cli("max_env_steps=300", "num_envs=2", "learning_starts=64", "out=c.pt", cwd=tmp_path, command="blendbench-train")
    assert first.returncode == 0, first.stderr
    before = rows(tmp_path / "c.csv")
    out = run_cli("max_env_steps=600", "num_envs=2", "learning_starts=64", "out=c.pt", "resume=c.pt", cwd=tmp_path, command="blendbench-train")
    assert out.returncode == 0, out.stderr
    after = rows(tmp_path / "c.csv")
    assert after[: len(before)] == before and int(after[-1]["env_steps"]) > int(before[-1]["env_steps"])


def test_keep_last_keeps_the_last_weights_instead_of_the_best_100_episode_means():
    last = train_copilot(tiny_settings(max_env_steps=100_000, max_episodes=110, updates_per_batch=1, keep="last"))
    assert last.weights == "last" and last.weights_episode == last.episodes and last.weights_mean100 == pytest.approx(last.mean100)


def test_the_linear_epsilon_schedule_and_the_new_settings_are_checked():
    s = tiny_settings(eps_decay_steps=1000, eps_min=0.02)
    assert epsilon(s, 0, 0) == 1.0 and epsilon(s, 99, 500) == pytest.approx(0.51) and epsilon(s, 0, 5000) == pytest.approx(0.02)
    assert tiny_settings(target_mean=None, grad_clip=None, alpha=None).target_mean is None
    for bad, named in [({"loss": "l1"}, "loss='l1'"), ({"hidden": [64, 0]}, "hidden=[64, 0]"), ({"alpha": 1.5}, "alpha=1.5"),
                       ({"grad_clip": -1.0}, "grad_clip=-1.0"), ({"eps_decay_steps": 0}, "eps_decay_steps=0")]:
        with pytest.raises(BlendbenchError, match=named.replace("[", r"\[").replace("]", r"\]")):
            tiny_settings(**bad)
