"""IDA on continuous commands: T from a critic per candidate pad, the continuous core, the CLI, the refusals."""

import json
import shutil

import numpy as np
import pytest

from blendbench.arbitrators import make_arbitrator
from blendbench.copilots.sac.actor import ContinuousExpert, shipped_continuous_expert
from blendbench.copilots.sac.train import train_sac
from blendbench.copilots.sac.settings import SACSettings
from blendbench.envs.core import SharedControlCore
from blendbench.errors import BlendbenchError
from blendbench.experts.ida import InterventionalAssistance, command_advantage
from blendbench.tasks import TASKS
from cli_helpers import run_cli

LANDER = "lunarlander_continuous"
ASSETS = shipped_continuous_expert().parent


def steer_to_pad(obs, actions):
    """A hand-made critic: the closer the lateral command to the pad's x, the better."""
    return -((actions[:, 1] - obs[:, 8]) ** 2)


def test_t_is_the_mean_sign_over_the_nine_pads_in_one_critic_call():
    calls = []

    def critic(obs, actions):
        calls.append(len(obs))
        return steer_to_pad(obs, actions)

    states = np.zeros((2, 9))
    states[:, 8] = [0.8, -0.8]  # the true pads: never read
    pilot, copilot = np.array([[0.0, 0.8], [0.0, 0.3]]), np.array([[0.0, 0.0], [0.0, 0.3]])
    pads = TASKS[LANDER].candidate_goals
    t = command_advantage(critic, states, pilot, copilot, pads)
    # lane 0: 0.0 beats 0.8 for the pads below 0.4 (6), ties at 0.4, loses above (2); lane 1: the same command
    assert t == pytest.approx([(6 - 2) / 9, 0.0]) and calls == [2 * 2 * len(pads)]


def test_the_continuous_core_gives_it_states_and_it_decides_per_lane(monkeypatch):
    seen = []

    def critic(obs, actions):
        seen.append(obs.copy())
        return -actions[:, 0] ** 2  # every pad prefers the main engine off

    monkeypatch.setattr(InterventionalAssistance, "expert_critic", classmethod(lambda cls, a: critic))
    lanes = [make_arbitrator("ida") for _ in range(3)]
    core = SharedControlCore(lanes, task=LANDER)
    assert all(a.task.name == LANDER and a.expert == shipped_continuous_expert() for a in lanes)
    for lane in range(3):
        core.reset(lane, seed=lane)
    states = core.states.copy()
    step = core.step([[1.0, 0.0], [0.0, 0.0], [0.5, 0.5]], [[0.0, 0.0], [1.0, 0.0], [0.5, 0.5]])
    assert step.sources == ["copilot", "pilot", "pilot"] and step.executed == [[0.0, 0.0], [0.0, 0.0], [0.5, 0.5]]
    assert np.allclose(seen[0][:27, :8], np.repeat(states[:, :8], 9, axis=0))


def test_the_shipped_expert_batched_equals_lane_by_lane():
    ida = make_arbitrator("ida")
    SharedControlCore([ida], task=LANDER)
    assert ida.expert_metadata["observation"] == "full" and ida.expert_metadata["env"]["flat"] is False
    rng = np.random.default_rng(0)
    states, a_h, a_r = rng.uniform(-0.5, 0.5, (32, 9)), rng.uniform(-1, 1, (32, 2)), rng.uniform(-1, 1, (32, 2))
    many = [ida] * 32
    actions, sources = InterventionalAssistance.decide_batch(many, a_h, a_r, states=states)
    moved = states.copy()
    moved[:, 8] = rng.uniform(-0.8, 0.8, 32)  # the true pad is never read
    assert np.array_equal(InterventionalAssistance.decide_batch(many, a_h, a_r, states=moved)[0], actions)
    single = [ida.decide(h, r, state=s) for h, r, s in zip(a_h, a_r, states)]
    assert np.array_equal(np.array([d.action for d in single]), actions) and [d.source for d in single] == sources


def one_line(match, build):
    with pytest.raises(BlendbenchError, match=match) as err:
        build()
    assert "\n" not in str(err.value)


def test_the_reachers_and_wrong_experts_are_one_line(tmp_path):
    for reacher in ("lunarreacher_continuous", "lunarreacher"):
        one_line("needs a finite set of candidate goals", lambda: SharedControlCore([make_arbitrator("ida")], task=reacher))
    pilot = ASSETS / "trained_pilot.pt"
    one_line("a discrete \\(DDQN\\) expert", lambda: SharedControlCore([make_arbitrator({"name": "ida", "expert": str(pilot)})], task=LANDER))
    one_line("a continuous \\(SAC\\) expert", lambda: SharedControlCore([make_arbitrator({"name": "ida", "expert": str(shipped_continuous_expert())})]))
    copilot = ASSETS / "lander_continuous_copilot.pt"
    one_line("sees the 'paper' view", lambda: make_arbitrator({"name": "ida", "expert": str(copilot)}))
    wrong = tmp_path / "wrong.pt"  # the copilot's 7-input networks, labelled an expert
    shutil.copy(copilot, wrong)
    wrong.with_suffix(".json").write_text(json.dumps({**json.loads(copilot.with_suffix(".json").read_text()), "observation": "full"}))
    one_line("of 9 inputs", lambda: make_arbitrator({"name": "ida", "expert": str(wrong)}))


def test_an_expert_trains_on_the_full_view_and_serves_as_the_override(tmp_path):
    settings = SACSettings.defaults("lander_continuous_expert").replace(
        max_env_steps=256, num_envs=2, learning_starts=128, batch_size=32, updates_per_batch=2, eval_episodes=1, progress=False
    )
    assert settings.observation == "full" and settings.flat is False
    out = tmp_path / "e.pt"
    train_sac(settings, name="e", out=out)
    expert = ContinuousExpert.load(out)
    assert expert.metadata["shapes"]["q0.0.weight"] == [64, 11] and expert.critic_batch(np.zeros((4, 9)), np.zeros((4, 2))).shape == (4,)
    ida = make_arbitrator({"name": "ida", "expert": str(out)})
    SharedControlCore([ida], task=LANDER)
    assert ida.expert == out.resolve()


def test_the_cli_flies_ida_on_the_continuous_lander(tmp_path):
    result = run_cli("env=lunarlander_continuous", "+arbitrator=ida", "pilot=laggy", "episodes=3", "leaderboard.write=false", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert "ida" in result.stdout
