"""The trained pilot: trained by the real loop, loaded from its checkpoint, batched, a base of noisy and laggy."""

import json

import numpy as np
import pytest

from blendbench.networks.checkpoint import save_checkpoint
from blendbench.copilots.ddqn.train import train_copilot
from blendbench.networks.network import make_network
from blendbench.copilots.ddqn.settings import TrainSettings
from blendbench.copilots.ddqn.copilot import Copilot
from blendbench.envs.lunar_lander import BlendLunarLander
from blendbench.errors import BlendbenchError
from blendbench.evaluation.condition import Condition, evaluate
from blendbench.pilots import LaggyPilot, TrainedPilot, make_pilot
from blendbench.pilots.trained import SHIPPED
from cli_helpers import run_cli

TINY = dict(max_env_steps=300, num_envs=2, frames_per_batch=64, learning_starts=64, batch_size=32, progress=False)


@pytest.fixture(scope="module")
def tiny_pilot(tmp_path_factory):
    """A pilot trained for a few hundred steps by the real training loop."""
    out = tmp_path_factory.mktemp("pilot") / "trained_pilot.pt"
    train_copilot(TrainSettings.defaults().replace(flat=False, **TINY), view="full", name="trained", out=out, command="test")
    return out


def states(n, seed=0):
    """`n` states of the real env, flown with random actions."""
    env, rng, out = BlendLunarLander(), np.random.default_rng(seed), []
    obs, _ = env.reset(seed=seed)
    while len(out) < n:
        out.append(obs)
        obs, _, terminated, truncated, _ = env.step(int(rng.integers(6)))
        if terminated or truncated:
            obs, _ = env.reset()
    return np.stack(out)


def test_a_trained_pilot_is_the_greedy_action_of_its_checkpoint(tiny_pilot):
    pilot = TrainedPilot(str(tiny_pilot))
    assert pilot.metadata["observation"] == "full" and pilot.metadata["layers"][0] == 9
    obs = states(40)
    assert TrainedPilot.act_batch([pilot, TrainedPilot(str(tiny_pilot))], obs[:2]).tolist() == [pilot.act(o) for o in obs[:2]]
    many = TrainedPilot.act_batch([TrainedPilot(str(tiny_pilot)) for _ in obs], obs)
    assert many.tolist() == [pilot.act(o) for o in obs]


def test_pilot_base_trained_makes_it_the_pilot_that_laggy_and_noisy_corrupt(tiny_pilot):
    config = {"name": "laggy", "lag_prob": 0.5, "base": {"name": "trained", "checkpoint": str(tiny_pilot)}}
    one, many = make_pilot(config), [make_pilot(config) for _ in range(5)]
    assert isinstance(one, LaggyPilot) and isinstance(one.base, TrainedPilot)
    obs = states(30, seed=3)
    for p in [one, *many]:
        p.reset(7)
    lanes = [LaggyPilot.act_batch(many, np.repeat(o[None], 5, axis=0)) for o in obs]
    assert [int(a[0]) for a in lanes] == [one.act(o) for o in obs]
    noisy = make_pilot({"name": "noisy", "base": {"name": "trained", "checkpoint": str(tiny_pilot)}})
    noisy.reset(0)
    assert 0 <= noisy.act(obs[0]) < 6


def test_a_checkpoint_of_the_wrong_size_is_a_one_line_error(tmp_path):
    path = tmp_path / "seven.pt"
    save_checkpoint(path, make_network(7).state_dict(), {"name": "seven"})
    with pytest.raises(BlendbenchError, match="pilot checkpoint .* takes 7 inputs: expected 9") as error:
        TrainedPilot(str(path))
    assert "\n" not in str(error.value)
    with pytest.raises(BlendbenchError, match="pilot checkpoint .* not found"):
        TrainedPilot(str(tmp_path / "nowhere.pt"))


def test_blendbench_train_agent_trained_pilot(tmp_path):
    tiny = ("max_env_steps=300", "num_envs=2", "learning_starts=64")
    out = run_cli("agent=trained_pilot", *tiny, "out=p.pt", cwd=tmp_path, command="blendbench-train")
    assert out.returncode == 0, out.stderr
    meta = json.loads((tmp_path / "p.json").read_text())
    assert (meta["name"], meta["observation"], meta["env"], meta["pilot"]) == ("trained", "full", {"flat": False}, None)
    out = run_cli("pilot=laggy", f"pilot.base={{name: trained, checkpoint: '{tmp_path / 'p.pt'}'}}", "+arbitrator=bl", "episodes=2",
                  "leaderboard.write=false", cwd=tmp_path)
    assert out.returncode == 0, out.stderr


def test_the_shipped_trained_pilot_lands_and_says_how_it_was_made():
    meta = TrainedPilot().metadata
    assert meta["command"].startswith("blendbench-train agent=trained_pilot") and meta["observation"] == "full"
    assert SHIPPED.stat().st_size < 50_000
    result = evaluate(Condition({"name": "lunarlander"}, {"name": "trained"}, {"name": "bl"}, episodes=20, bootstrap=10), Copilot.load())
    assert result.summaries["success_rate"].mean >= 0.5
