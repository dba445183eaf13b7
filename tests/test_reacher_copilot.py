"""DDQN on the discrete Lunar Reacher: the task is a training setting, recorded; continuous tasks are refused; the shipped copilot."""

import json

import numpy as np
import pytest
from hydra import compose, initialize_config_module
from torchrl.envs.utils import check_env_specs

from blendbench.copilots.ddqn.copilot import Copilot
from blendbench.copilots.ddqn.train import train_copilot, train_from_config
from blendbench.copilots.ddqn.settings import TrainSettings
from blendbench.copilots.ddqn.lanes import TrainingLanes
from blendbench.envs.observations import observation_size
from blendbench.errors import BlendbenchError

from training_helpers import tiny_settings

TINY_OVERRIDES = ["max_env_steps=300", "num_envs=2", "frames_per_batch=64", "learning_starts=64", "batch_size=32", "eval_episodes=2", "progress=false"]


def test_the_reacher_lanes_meet_torchrls_env_contract_and_the_full_view_sees_the_target():
    check_env_specs(TrainingLanes("paper", 2, seed=0, flat=False, task="lunarreacher"))
    lanes = TrainingLanes("full", 2, seed=0, flat=False, task="lunarreacher")
    assert lanes.reset()["observation"].shape == (2, 10) == (2, observation_size("full", "lunarreacher"))


def test_training_on_the_reacher_writes_a_checkpoint_naming_its_task(tmp_path):
    result = train_copilot(tiny_settings(task="lunarreacher", flat=False), out=tmp_path / "r.pt", command="test reacher")
    meta = json.loads((tmp_path / "r.json").read_text())
    assert meta["task"] == meta["settings"]["task"] == "lunarreacher" and meta["layers"][0] == 7
    assert result.env_steps >= 300 and np.isfinite(result.returns).all()
    assert train_copilot(tiny_settings(max_env_steps=64), out=tmp_path / "l.pt").env_steps == 64
    assert json.loads((tmp_path / "l.json").read_text())["task"] == "lunarlander"  # the default, as before


def test_agent_reacher_copilot_trains_the_reacher_and_keeps_an_evaluation(tmp_path):
    with initialize_config_module("blendbench.conf", version_base="1.3"):
        cfg = compose("train", overrides=["agent=reacher_copilot", *TINY_OVERRIDES, f"out={tmp_path / 'r.pt'}"])
    train_from_config(cfg)
    meta = json.loads((tmp_path / "r.json").read_text())
    assert (meta["name"], meta["task"], meta["observation"], meta["env"], meta["weights"]) == ("reacher", "lunarreacher", "paper", {"flat": False}, "best eval")


@pytest.mark.parametrize("task", ["lunarlander_continuous", "lunarreacher_continuous"])
def test_ddqn_on_a_continuous_task_is_a_one_line_error_before_training(task, tmp_path):
    with initialize_config_module("blendbench.conf", version_base="1.3"):
        cfg = compose("train", overrides=[f"task={task}", f"out={tmp_path / 'c.pt'}"])
    with pytest.raises(BlendbenchError, match=f"task='{task}' is not allowed: .*discrete actions, one of lunarlander, lunarreacher") as err:
        train_from_config(cfg)
    assert "\n" not in str(err.value) and not list(tmp_path.iterdir())


def test_the_shipped_reacher_copilot_loads_and_says_how_it_was_made():
    copilot = Copilot.from_config({"name": "reacher", "observation": "paper", "checkpoint": None})
    meta = copilot.metadata
    assert copilot.checkpoint.name == "reacher_copilot.pt" and meta["task"] == "lunarreacher" and meta["env"] == {"flat": False}
    assert meta["command"].startswith("blendbench-train agent=reacher_copilot") and meta["weights"] == "best eval"
    assert TrainSettings.from_mapping(meta["settings"]).task == "lunarreacher"
    assert copilot.q_values(np.zeros(7)).shape == (6,)


def test_resuming_a_run_of_another_task_is_a_one_line_error(tmp_path):
    train_copilot(tiny_settings(max_env_steps=64), out=tmp_path / "l.pt", save_training_state=True)
    with pytest.raises(BlendbenchError, match="trained on task lunarlander: this run's is task=lunarreacher") as err:
        train_copilot(tiny_settings(task="lunarreacher", flat=False), resume=tmp_path / "l.pt")
    assert "\n" not in str(err.value)
