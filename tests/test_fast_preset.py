"""preset=fast (conf/preset/fast.yaml): it trains and says so; n-step frames; prioritized replay; a bad name."""

import json

import numpy as np
import pytest
import torch
from tensordict import TensorDict

from blendbench.copilots.ddqn.copilot import Copilot
from blendbench.copilots.ddqn.train import train_copilot
from blendbench.copilots.ddqn.replay import replay_frames
from blendbench.copilots.ddqn.settings import TrainSettings
from blendbench.errors import BlendbenchError

from cli_helpers import run_cli
from training_helpers import tiny_settings

TINY_CLI = ("max_env_steps=300", "num_envs=2", "frames_per_batch=64", "learning_starts=64", "batch_size=32")


def test_blendbench_train_preset_fast_writes_a_checkpoint_naming_its_preset(tmp_path):
    out = run_cli("preset=fast", *TINY_CLI, "out=run/c.pt", cwd=tmp_path, command="blendbench-train")
    assert out.returncode == 0, out.stderr
    meta = json.loads((tmp_path / "run" / "c.json").read_text())
    assert meta["preset"] == "fast" and meta["command"].startswith("blendbench-train preset=fast")
    assert meta["settings"]["n_steps"] == TrainSettings.defaults("fast").n_steps > 1
    assert meta["layers"] == [7, 32, 64, 32, 16, 6] and meta["env"] == {"flat": True}  # the paper copilot's network and env
    assert Copilot.load(tmp_path / "run" / "c.pt").metadata["env_steps"] >= 300


def test_a_bad_preset_name_is_a_one_line_error(tmp_path):
    out = run_cli("preset=turbo", cwd=tmp_path, command="blendbench-train")
    assert out.returncode == 2
    [line] = out.stderr.strip().splitlines()
    assert line.startswith("blendbench: error: ") and "preset 'turbo'" in line and "fast" in line and "paper" in line
    with pytest.raises(BlendbenchError, match="unknown preset 'turbo'"):
        TrainSettings.defaults("turbo")


def test_the_paper_preset_is_conf_train_yaml_as_it_is():
    paper = TrainSettings.defaults("paper")
    assert paper.preset == "paper" and paper.n_steps == 1 and paper.replay == "uniform" and paper.loss == "l2"


def _frames(rewards, terminated):
    """A batch of one lane, as the Collector gives it: (lanes, steps)."""
    steps = len(rewards)
    term = torch.tensor(terminated).reshape(1, steps, 1)
    return TensorDict(
        {
            "observation": torch.arange(steps, dtype=torch.float32).reshape(1, steps, 1),
            "next": {
                "observation": torch.arange(1, steps + 1, dtype=torch.float32).reshape(1, steps, 1),
                "reward": torch.tensor(rewards, dtype=torch.float32).reshape(1, steps, 1),
                "done": term.clone(),
                "terminated": term,
                "executed_action": torch.zeros(1, steps, dtype=torch.int64),
            },
        },
        batch_size=(1, steps),
    )


def test_n_step_frames_sum_discounted_rewards_and_stop_at_the_episode_end():
    frames = replay_frames(_frames([1.0, 2.0, 4.0, 8.0], [False, True, False, False]), gamma=0.5, n_steps=2)
    # step 0 looks 2 ahead into its episode's end: r0 + 0.5 r1, next = the final observation, terminated
    assert frames["next", "reward"].reshape(-1).tolist() == [2.0, 2.0, 8.0, 8.0]
    assert frames["steps_to_next_obs"].reshape(-1).tolist() == [2, 1, 2, 1]  # the batch's last step looks 1 ahead
    assert frames["next", "observation"].reshape(-1).tolist() == [2.0, 2.0, 4.0, 4.0]
    assert frames["next", "terminated"].reshape(-1).tolist() == [True, True, False, False]


def test_prioritized_replay_trains_or_says_in_one_line_why_it_cannot():
    settings = tiny_settings(replay="prioritized", n_steps=3, loss="smooth_l1", max_env_steps=400)
    try:
        result = train_copilot(settings)
    except BlendbenchError as err:  # torchrl's C++ sum trees do not load against this torch (torchrl 0.14.1, torch 2.13)
        assert "replay=prioritized is not available" in str(err) and "\n" not in str(err)
        return
    assert result.env_steps >= 400 and np.isfinite(result.returns).all()
