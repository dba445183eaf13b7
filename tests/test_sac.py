"""The SAC continuous copilots: the lanes, the real torchrl loop on tiny budgets, the CLI, and the numpy copilot."""

import json

import numpy as np
import pytest
import torch
from tensordict import TensorDict
from torchrl.envs.utils import ExplorationType, check_env_specs, set_exploration_type

from blendbench.copilots.sac.actor import ContinuousCopilot
from blendbench.copilots.sac.greedy import greedy_episodes
from blendbench.copilots.sac.lanes import OUTCOMES, ContinuousLanes
from blendbench.copilots.sac.train import train_sac
from blendbench.copilots.sac.networks import make_actor, make_qvalue
from blendbench.copilots.sac.settings import SACSettings
from blendbench.errors import BlendbenchError
from cli_helpers import run_cli
from training_helpers import csv_rows

# a few hundred env steps: 2 landers, updates from the 3rd batch on, one evaluation at the end
TINY = dict(max_env_steps=384, num_envs=2, frames_per_batch=64, learning_starts=128, batch_size=32, updates_per_batch=4,
            eval_interval=10_000, eval_episodes=2, progress=False)


def tiny(agent="lander_continuous_copilot", **changes) -> SACSettings:
    return SACSettings.defaults(agent).replace(**{**TINY, **changes})


LANDER, REACHER = "lunarlander_continuous", "lunarreacher_continuous"


@pytest.mark.parametrize("task,flat", [(LANDER, True), (LANDER, False), (REACHER, False)])
def test_lanes_are_a_seeded_batched_torchrl_env(task, flat):
    lanes = ContinuousLanes(task, 3, seed=5, flat=flat)
    check_env_specs(lanes)
    runs = []
    for _ in range(2):
        lanes = ContinuousLanes(task, 3, seed=5, flat=flat)
        td, observations, ended = lanes.reset(), [], 0
        torch.manual_seed(0)
        for _ in range(200):
            td["action"] = torch.rand(3, 2) * 2 - 1
            stepped, td = lanes.step_and_maybe_reset(td)
            observations.append(stepped["next", "observation"].clone())
            done = stepped["next", "done"].reshape(-1)
            ended += int(done.sum())
            assert (stepped["next", "outcome"][done] > 0).all() and (stepped["next", "outcome"][~done] == 0).all()
        assert td["observation"].shape == (3, 7) and lanes.states.shape[1] == (9 if task == LANDER else 10)
        runs.append((torch.stack(observations), ended))
    assert torch.equal(runs[0][0], runs[1][0]) and runs[0][1] > 0  # random flights crash within 200 steps: lanes auto-reset


def test_the_view_is_goal_blind():
    lanes = ContinuousLanes(REACHER, 2, seed=0, flat=False)
    td = lanes.reset()
    assert np.array_equal(td["observation"].numpy(), lanes.states[:, 1:8])


def test_tiny_training_writes_a_checkpoint_the_numpy_copilot_flies(tmp_path):
    out = tmp_path / "c.pt"
    result = train_sac(tiny(), name="tiny", out=out, command="test")
    assert result.env_steps == 384 and result.stopped == "max_env_steps" and result.weights == "best eval"
    metadata = json.loads(out.with_suffix(".json").read_text())
    assert metadata["algorithm"] == "sac" and metadata["settings"]["updates_per_batch"] == 4 and metadata["command"] == "test"
    assert set(metadata["versions"]) >= {"torch", "torchrl"} and metadata["evaluation"]["kept_env_steps"] == 384
    rows = csv_rows(out.with_suffix(".csv"))
    assert list(rows[0]) == ["episode", "env_steps", "return", "mean100", "alpha", "wall_s"] and len(rows) == result.episodes

    copilot = ContinuousCopilot.load(out)
    assert (copilot.view, copilot.name, copilot.checkpoint) == ("paper", "tiny", out)
    obs = np.random.default_rng(0).normal(size=(5, 7))
    actions = copilot.actions_batch(obs)
    assert actions.shape == (5, 2) and actions.dtype == np.float64 and np.abs(actions).max() <= 1
    assert np.allclose(copilot.act(obs[0]), actions[0])

    # the numpy forms are the torch networks' deterministic action and clipped double-Q value
    state = torch.load(out)
    actor, q = make_actor([64, 64]), make_qvalue([64, 64])
    actor.module[0].module[0].load_state_dict({k.removeprefix("actor."): v for k, v in state.items() if k.startswith("actor.")})
    with set_exploration_type(ExplorationType.DETERMINISTIC):
        torch_actions = actor(TensorDict(observation=torch.tensor(obs, dtype=torch.float32), batch_size=[5]))["action"]
    assert np.allclose(torch_actions.detach().numpy(), actions, atol=1e-5)
    values = []
    for head in ("q0", "q1"):
        q.module.load_state_dict({k.removeprefix(head + "."): v for k, v in state.items() if k.startswith(head + ".")})
        pair = TensorDict(observation=torch.tensor(obs, dtype=torch.float32), action=torch.tensor(actions, dtype=torch.float32), batch_size=[5])
        values.append(q(pair)["state_action_value"].detach().numpy()[:, 0])
    assert np.allclose(copilot.critic_batch(obs, actions), np.minimum(*values), atol=1e-4)

    returns, outcomes, on_pad = greedy_episodes(copilot.actions_batch, LANDER, False, 2, seed=0)
    assert returns.shape == on_pad.shape == (2,) and not np.isnan(returns).any() and set(outcomes) <= set(OUTCOMES[1:])


def test_the_same_seed_trains_the_same_weights():
    a, b = (train_sac(tiny(max_env_steps=192, learning_starts=64, keep="last"), name=name) for name in "ab")
    assert all(torch.equal(a.state_dict[k], b.state_dict[k]) for k in a.state_dict)


def test_blendbench_train_trains_a_continuous_copilot(tmp_path):
    out = tmp_path / "r.pt"
    args = [f"{k}={v}" for k, v in TINY.items() if k != "progress"]
    result = run_cli("agent=reacher_continuous_copilot", f"out={out}", *args, cwd=tmp_path, command="blendbench-train")
    assert result.returncode == 0, result.stderr
    metadata = json.loads(out.with_suffix(".json").read_text())
    assert metadata["name"] == "reacher_continuous" and metadata["task"] == REACHER and metadata["env_steps"] == 384
    assert metadata["command"].startswith("blendbench-train agent=reacher_continuous_copilot")
    assert ContinuousCopilot.load(out).actions_batch(np.zeros((1, 7))).shape == (1, 2)


def test_sac_refuses_ddqn_settings_and_a_flat_reacher():
    values = {**tiny().as_dict(), "algorithm": "sac", "eps_decay": 0.5}
    with pytest.raises(BlendbenchError, match="eps_decay=0.5 is not allowed with algorithm=sac"):
        SACSettings.from_mapping(values)
    with pytest.raises(BlendbenchError, match="flat=true is not allowed with task=lunarreacher_continuous"):
        tiny("reacher_continuous_copilot", flat=True)
    with pytest.raises(BlendbenchError, match=r"tau=0.0 is not allowed: tau must be a number in \(0, 1\]"):
        tiny(tau=0)


def test_bad_checkpoints_are_one_line_errors(tmp_path):
    out = tmp_path / "c.pt"
    train_sac(tiny(max_env_steps=128, keep="last"), name="c", out=out)
    metadata = json.loads(out.with_suffix(".json").read_text())

    def refused(path, match):
        with pytest.raises(BlendbenchError, match=match) as err:
            ContinuousCopilot.load(path)
        assert "\n" not in str(err.value)

    refused(tmp_path / "missing.pt", "not found")
    corrupt = tmp_path / "corrupt.pt"
    corrupt.write_bytes(b"not a checkpoint")
    corrupt.with_suffix(".json").write_text(json.dumps(metadata))
    refused(corrupt, "unreadable")
    out.with_suffix(".json").write_text(json.dumps({**metadata, "hidden": [32, 32]}))
    refused(out, "does not hold the 32-32 actor")
    out.with_suffix(".json").write_text(json.dumps({**metadata, "algorithm": None}))
    refused(out, "not trained by SAC")
    out.with_suffix(".json").write_text(json.dumps(metadata))
    with pytest.raises(BlendbenchError, match=r"expected \(N, 7\)"):
        ContinuousCopilot.load(out).actions_batch(np.zeros((3, 9)))
