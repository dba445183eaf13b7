"""Every task in the one core: the registries' checks, the reacher's target, arbitration on continuous commands,
and a task/arbitrator mismatch refused in one line before any episode."""

import math

import gymnasium
import numpy as np
import pettingzoo
import pytest
from gymnasium.utils.env_checker import check_env
from pettingzoo.test import parallel_api_test, parallel_seed_test

import blendbench.envs  # noqa: F401  (registers the ids)
from blendbench.arbitrators import make_arbitrator
from blendbench.envs.core import SharedControlCore
from blendbench.envs.landers import make_lander
from blendbench.envs.lunar_reacher import TARGET_RADIUS, BlendLunarReacher
from blendbench.errors import BlendbenchError
from blendbench.tasks import TASKS
from cli_helpers import run_cli


@pytest.mark.parametrize("name", list(TASKS))
def test_each_task_passes_gymnasiums_and_pettingzoos_checks(name):
    task = TASKS[name]
    check_env(gymnasium.make(task.lander_id).unwrapped, skip_render_check=True)
    make = lambda: pettingzoo.make("parallel", task.shared_id, arbitrator="abeta", beta=0.5)  # noqa: E731
    parallel_api_test(make(), num_cycles=300)
    parallel_seed_test(make)
    env = make()
    assert env.observation_space("pilot").shape == (task.obs_size,)
    assert env.observation_space("copilot").shape == (7,)  # the copilot never sees the goal
    assert isinstance(env.action_space("pilot"), gymnasium.spaces.Box if task.continuous else gymnasium.spaces.Discrete)


def test_the_reacher_draws_its_target_in_the_side_quarters_of_the_upper_half():
    env = BlendLunarReacher()
    width, height = 20.0, 400 / 30
    for seed in range(200):
        obs, info = env.reset(seed=seed)
        x, y = env.target
        assert TARGET_RADIUS <= x < width / 4 or 3 * width / 4 <= x <= width - TARGET_RADIUS
        assert height / 2 + TARGET_RADIUS <= y <= height - TARGET_RADIUS
        assert obs[8:].tolist() == pytest.approx(list(info["target"]), abs=1e-6)
    first = env.reset(seed=5)[0]
    assert np.array_equal(env.reset(seed=5)[0], first)


def test_reaching_the_target_is_success_and_its_end_reward_follows_the_scoring():
    for scoring, bonus in (("blendbench", 100.0), ("yoneda", 1000.0)):
        env = BlendLunarReacher(scoring=scoring)
        env.reset(seed=1)
        env.target = tuple(env.lander.position)  # the target where the lander is: the next step reaches it
        _, reward, terminated, truncated, info = env.step(0)
        assert (reward, terminated, truncated, info["outcome"]) == (bonus, True, False, "success")


def test_the_reacher_shaping_doubles_the_distance_term():
    env = BlendLunarReacher()
    env.reset(seed=0)
    values = [0.3, 0.4, 0.1, -0.2, 0.05, 0.0, 1.0, 0.0, -0.3, 0.9]
    expected = -200 * math.hypot(0.6, -0.5) - 100 * math.hypot(0.1, -0.2) - 100 * 0.05 + 10
    assert env.shaping(*values) == pytest.approx(expected)


def test_the_continuous_landers_refuse_a_bad_command_in_one_line():
    lander = make_lander("lunarlander_continuous")
    lander.reset(seed=0)
    for bad, says in (([1.5, 0.0], r"\[1.5, 0.0\] is not allowed"), ([float("nan"), 0.0], "nan"), ([0.1], r"shape \(1, 1\)")):
        with pytest.raises(BlendbenchError, match=says):
            lander.step(np.array(bad))


def test_blend_averages_the_two_commands_and_abeta_picks_one_whole():
    h, r = np.array([[1.0, -1.0], [0.0, 0.6]]), np.array([[-1.0, 1.0], [1.0, 0.0]])
    blend = make_arbitrator({"name": "blend", "beta": 0.25})
    actions, sources = type(blend).decide_batch([blend, blend], h, r)
    assert actions.tolist() == [[0.5, -0.5], pytest.approx([0.25, 0.45])] and sources == ["blend", "blend"]
    abeta = [make_arbitrator({"name": "abeta", "beta": 0.5}) for _ in range(2)]
    for i, a in enumerate(abeta):
        a.start_episode(i)
    actions, sources = type(abeta[0]).decide_batch(abeta, h, r)
    for row, source, pilot, copilot in zip(actions.tolist(), sources, h.tolist(), r.tolist()):
        assert row == (copilot if source == "copilot" else pilot)


def test_hoai_hands_over_inside_its_dead_band_only():
    hoai = make_arbitrator({"name": "hoai", "deadband": 0.1})
    h = np.array([[0.0, 0.0], [0.05, -0.1], [-1.0, 0.0], [0.0, 0.2]])  # no input, still none, main off is an input, a nudge
    r = np.full((4, 2), 0.7)
    _, sources = type(hoai).decide_batch([hoai] * 4, h, r)
    assert sources == ["copilot", "copilot", "pilot", "pilot"]
    with pytest.raises(BlendbenchError, match="deadband=0.6 is not allowed"):
        make_arbitrator({"name": "hoai", "deadband": 0.6})


def test_a_core_flies_continuous_commands_and_refuses_a_discrete_only_rule():
    core = SharedControlCore([make_arbitrator({"name": "blend", "beta": 0.5}) for _ in range(3)], task="lunarreacher_continuous")
    for lane in range(3):
        core.reset(lane, seed=lane)
    out = core.step(np.zeros((3, 2)), np.tile([0.8, 0.0], (3, 1)))
    assert out.observations.shape == (3, 10) and out.executed == [[float(np.float32(0.4)), 0.0]] * 3  # the Box's float32
    with pytest.raises(BlendbenchError, match="arbitrator 'qblend' supports discrete actions, and env lunarlander_continuous has continuous"):
        SharedControlCore([make_arbitrator({"name": "qblend", "alpha": 0.5})], task="lunarlander_continuous")
    with pytest.raises(BlendbenchError, match="copilot observation 'reddy' is not one of lunarreacher's"):
        SharedControlCore([make_arbitrator("bl")], "reddy", task="lunarreacher")


@pytest.mark.parametrize(
    "args, message",
    [
        (["env=lunarlander", "+arbitrator=blend"], "arbitrator 'blend' supports continuous actions, and env lunarlander has discrete ones"),
        (["env=lunarlander_continuous", "+arbitrator=qblend"], "arbitrator 'qblend' supports discrete actions, and env lunarlander_continuous"),
        (["env=nosuch"], "unknown env 'nosuch': allowed are lunarlander, lunarlander_continuous, lunarreacher"),
    ],
)
def test_a_mismatch_is_one_line_before_any_episode(tmp_path, args, message):
    out = run_cli(*args, "episodes=2", cwd=tmp_path)
    assert out.returncode == 2 and message in out.stderr, out.stderr
    assert len(out.stderr.strip().splitlines()) == 1, out.stderr
    assert not (tmp_path / "results").exists()
