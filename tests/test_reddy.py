"""Reddy et al.'s copilots: the pilot in the loop, the executed action in replay, α blending, configs, CLI."""

import json

import numpy as np
import pytest
from hydra import compose, initialize_config_module
from omegaconf import OmegaConf

from blendbench.arbitrators.qblend import q_blend
from blendbench.copilots.common.checkpoints import shipped_checkpoint
from blendbench.copilots.ddqn.copilot import Copilot
from blendbench.copilots.ddqn.train import _make_collector, train_copilot
from blendbench.copilots.ddqn.policy import LanePolicy
from blendbench.copilots.ddqn.replay import replay_frames
from blendbench.networks.network import forward, make_network, numpy_layers
from blendbench.copilots.ddqn.settings import TrainSettings
from blendbench.copilots.ddqn.lanes import TrainingLanes
from blendbench.errors import BlendbenchError
from blendbench.pilots import NoopPilot, SensorPilot, register_pilot
from cli_helpers import run_cli

TABLE2_ALPHA = {"laggy": 0.7, "noisy": 0.4, "noop": 0.0, "sensor": 0.0}
LAGGY = {"name": "laggy", "base": "optimal", "lag_prob": 0.8}


def reddy_settings(**changes):
    """Reddy's recipe (conf/agent/reddy.yaml) on a tiny budget."""
    with initialize_config_module("blendbench.conf", version_base="1.3"):
        cfg = compose("train", overrides=["agent=reddy_laggy"])
    tiny = dict(max_env_steps=400, num_envs=2, frames_per_batch=64, learning_starts=64, progress=False)
    return TrainSettings.from_mapping(OmegaConf.to_container(cfg, resolve=True)).replace(**{**tiny, **changes})


@register_pilot("test_counting")
class CountingPilot(NoopPilot):
    """The noop pilot, counting how often it is asked."""

    asked = started = 0

    def act(self, observation):
        CountingPilot.asked += 1
        return super().act(observation)

    def reset(self, seed=None):
        super().reset(seed)
        CountingPilot.started += 1


def collect(pilot, alpha, eps=0.0, steps=64):
    """One batch of the training's own Collector: its replay frames, and the weights that chose the actions."""
    settings = reddy_settings(alpha=alpha, frames_per_batch=steps)
    layers = numpy_layers(make_network(15, settings.hidden).state_dict())
    policy = LanePolicy(layers, alpha, np.random.default_rng(0))
    policy.epsilon = eps
    collector = _make_collector(TrainingLanes("reddy", 2, seed=0, flat=False, pilot=pilot, alpha=alpha), policy, settings)
    frames = replay_frames(next(iter(collector)), 0.99, 1)
    collector.shutdown()
    return frames, layers


def test_replay_holds_the_executed_action_blended_with_the_pilots():
    frames, layers = collect(LAGGY, alpha=0.4)
    obs, actions = frames["observation"].numpy(), frames["action"].numpy()
    pilot_actions = obs[:, 9:].argmax(axis=1)  # the one-hot of the pilot's action of that state
    expected, _ = q_blend(forward(layers, obs), pilot_actions, np.full(len(obs), 0.4))
    assert np.array_equal(actions, expected)
    always_pilot, _ = collect(LAGGY, alpha=1.0)  # α = 1 executes the pilot's action every step
    assert np.array_equal(always_pilot["action"].numpy(), always_pilot["observation"].numpy()[:, 9:].argmax(axis=1))


def test_with_alpha_zero_the_copilot_is_epsilon_greedy_on_its_own_q_values():
    frames, layers = collect({"name": "sensor"}, alpha=0.0, eps=0.0)
    assert np.array_equal(frames["action"].numpy(), forward(layers, frames["observation"].numpy()).argmax(axis=1))
    explored, _ = collect({"name": "sensor"}, alpha=0.0, eps=1.0)
    assert len(np.unique(explored["action"].numpy())) == 6


def test_the_pilot_is_asked_once_per_state_and_is_never_blind():
    CountingPilot.asked = CountingPilot.started = 0
    lanes = TrainingLanes("reddy", 3, seed=1, flat=False, pilot={"name": "test_counting"})
    steps = 300
    lanes.rollout(steps, break_when_any_done=False)  # random actions (torch's global RNG); resets each lane whose episode ends
    started = CountingPilot.started  # counted, not inferred from `done`: an episode ending on the last step starts no next one
    assert started > 3 and CountingPilot.asked == 3 * steps + started  # every state once: the next one of each step, each episode's first

    sensor = TrainingLanes("reddy", 4, seed=2, flat=False, pilot={"name": "sensor"})
    first = sensor.reset()
    assert np.all(first["observation"][:, 8].numpy() == 0.0)  # the copilot does not see the pad ...
    seen = [SensorPilot().act(state) for state in sensor.states]  # ... the pilot does
    assert first["pilot_action"].tolist() == seen and np.any(sensor.states[:, 8] != 0.0)


def test_training_a_reddy_copilot_records_its_pilot_and_alpha(tmp_path):
    out = tmp_path / "reddy_laggy_copilot.pt"
    result = train_copilot(reddy_settings(), view="reddy", name="reddy_laggy", pilot=LAGGY, out=out, command="test")
    copilot = Copilot.load(out, view="reddy")
    meta = copilot.metadata
    assert meta["pilot"] == LAGGY and meta["alpha"] == 0.7 and meta["observation"] == "reddy"
    assert meta["layers"] == [15, 64, 64, 6] and meta["settings"]["loss"] == "smooth_l1" and meta["settings"]["grad_clip"] == 10.0
    assert result.env_steps >= 400 and copilot.q_values(np.zeros(15)).shape == (6,)


def test_a_reddy_copilot_needs_a_pilot_and_blending_needs_one_too():
    with pytest.raises(BlendbenchError, match="needs a pilot in the loop"):
        train_copilot(reddy_settings(), view="reddy")
    with pytest.raises(BlendbenchError, match="without a pilot in the loop"):
        train_copilot(reddy_settings(alpha=0.5), view="paper")


@pytest.mark.parametrize("pilot", sorted(TABLE2_ALPHA))
def test_each_agent_config_trains_with_its_pilot_and_table2_alpha(pilot):
    with initialize_config_module("blendbench.conf", version_base="1.3"):
        cfg = compose("train", overrides=[f"agent=reddy_{pilot}"])
    assert (cfg.name, cfg.observation, cfg.pilot.name, cfg.alpha) == (f"reddy_{pilot}", "reddy", pilot, TABLE2_ALPHA[pilot])
    assert cfg.out == f"copilots/reddy_{pilot}_copilot.pt" and cfg.flat is False and list(cfg.hidden) == [64, 64]
    with initialize_config_module("blendbench.conf", version_base="1.3"):
        evaluation = compose("config", overrides=[f"copilot=reddy_{pilot}"])
    assert (evaluation.copilot.observation, evaluation.copilot.checkpoint) == ("reddy", None)


def test_the_reddy_copilot_group_follows_the_pilot():
    with initialize_config_module("blendbench.conf", version_base="1.3"):
        cfg = compose("config", overrides=["copilot=reddy", "pilot=noisy"])
    assert cfg.copilot.name == "reddy_noisy"
    assert shipped_checkpoint("reddy_noisy").name == "reddy_noisy_copilot.pt"


@pytest.mark.parametrize("pilot", sorted(TABLE2_ALPHA))
def test_the_shipped_reddy_copilots_say_how_they_were_trained(pilot):
    copilot = Copilot.from_config({"name": f"reddy_{pilot}", "observation": "reddy", "checkpoint": None})
    meta = copilot.metadata
    assert meta["pilot"]["name"] == pilot and meta["alpha"] == TABLE2_ALPHA[pilot]
    assert meta["command"].startswith(f"blendbench-train agent=reddy_{pilot}") and meta["observation"] == "reddy"


def test_blendbench_train_and_evaluate_a_reddy_copilot(tmp_path):
    out = run_cli("agent=reddy_noop", "max_env_steps=300", "num_envs=2", "learning_starts=64", "out=r.pt", cwd=tmp_path, command="blendbench-train")
    assert out.returncode == 0, out.stderr
    meta = json.loads((tmp_path / "r.json").read_text())
    assert meta["pilot"] == {"name": "noop"} and meta["alpha"] == 0.0 and (tmp_path / "r.state.pt").is_file()
    out = run_cli("copilot=reddy_noop", f"copilot.checkpoint={tmp_path / 'r.pt'}", "pilot=sensor", "+arbitrator=qblend", "alpha=0.3",
                  "episodes=2", "leaderboard.write=false", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    assert "copilot=reddy_noop" in out.stdout and "qblend alpha=0.3" in out.stdout
