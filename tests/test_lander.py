"""The modified Lunar Lander: gymnasium's checks, seeding, actions, pad, reward, outcomes."""

import math

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import blendbench  # noqa: F401  (registers the ids)
from blendbench.envs.lunar_lander import PAD_CHUNKS, BlendLunarLander, pad_x_of_chunk, split_action
from blendbench.errors import BlendbenchError


@pytest.mark.parametrize("flat", [False, True])
def test_passes_gymnasiums_check_env(flat):
    check_env(gym.make("blendbench/LunarLander-v0", flat=flat).unwrapped, skip_render_check=True)


def test_spaces():
    env = BlendLunarLander()
    assert env.action_space.n == 6
    assert env.observation_space.shape == (9,)


def test_reset_seed_reproduces_terrain_pad_and_push():
    a, b = BlendLunarLander(), BlendLunarLander()
    for seed in range(5):
        obs_a, _ = a.reset(seed=seed)
        obs_b, _ = b.reset(seed=seed)
        assert np.array_equal(obs_a, obs_b)
        assert np.array_equal(a.terrain(), b.terrain())
        assert a.pad_chunk == b.pad_chunk
        for action in [3, 4, 5, 0, 1, 2] * 10:
            out_a, out_b = a.step(action), b.step(action)
            assert np.array_equal(out_a[0], out_b[0]) and out_a[1] == out_b[1]


def test_pad_is_drawn_from_all_nine_inner_chunks_and_the_ground_under_it_is_flat():
    env = BlendLunarLander()
    seen = set()
    for seed in range(200):
        obs, _ = env.reset(seed=seed)
        seen.add(env.pad_chunk)
        assert obs[8] == pytest.approx(pad_x_of_chunk(env.pad_chunk))
        ground = env.terrain()
        k = env.pad_chunk
        assert np.ptp(ground[k - 1 : k + 2, 1]) < 1e-6, "the pad and its two segments are level"
        x1, x2 = env.pad_bounds()
        assert x1 < obs[8] < x2
    assert seen == set(PAD_CHUNKS)
    assert sorted(round(pad_x_of_chunk(k), 6) for k in PAD_CHUNKS) == pytest.approx(np.arange(-0.8, 0.81, 0.2))


def test_flat_variant_has_level_ground_and_ignores_the_pad_in_its_reward():
    env = BlendLunarLander(flat=True)
    env.reset(seed=3)
    assert np.ptp(env.terrain()[:, 1]) < 1e-6
    obs = np.array([0.5, 0.2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.8], dtype=np.float32)
    assert env.shaping(*obs.tolist()) == pytest.approx(-100 * 0.2)


def test_equation_2_shaping_measures_distance_to_the_pad():
    env = BlendLunarLander()
    env.reset(seed=0)
    obs = np.array([0.3, 0.4, 0.1, -0.2, 0.05, 0.0, 1.0, 0.0, -0.3], dtype=np.float32)
    expected = -100 * math.hypot(0.6, 0.4) - 100 * math.hypot(0.1, -0.2) - 100 * 0.05 + 10
    assert env.shaping(*obs.tolist()) == pytest.approx(expected, rel=1e-5)


def test_action_encoding_and_engine_commands():
    assert [split_action(a) for a in range(6)] == [(0, 0), (0, 1), (0, 2), (1, 0), (1, 1), (1, 2)]
    env = BlendLunarLander(throttle=0.75)
    assert env.continuous_command(0).tolist() == [-1.0, 0.0]
    assert env.continuous_command(4).tolist() == [0.75, -0.75]
    assert env.continuous_command(2).tolist() == [-1.0, 0.75]


def test_steer_left_pushes_the_lander_left():
    vx = {}
    for action in (1, 2):
        env = BlendLunarLander()
        env.reset(seed=1)
        for _ in range(20):
            obs, *_ = env.step(action)
        vx[action] = obs[2]
    assert vx[1] < vx[2]


def test_main_engine_costs_fuel():
    env = BlendLunarLander(flat=True)
    env.reset(seed=0)
    # hovering costs 0.3 * 0.875 per step on top of the shaping difference
    _, r_main, *_ = env.step(3)
    env.reset(seed=0)
    _, r_off, *_ = env.step(0)
    assert r_main != r_off


def test_free_fall_crashes_with_minus_100():
    env = BlendLunarLander()
    env.reset(seed=0)
    while True:
        obs, reward, terminated, truncated, info = env.step(0)
        if terminated or truncated:
            break
    assert terminated and info == {"outcome": "crash", "on_pad": False}
    assert reward == -100.0


def test_timeout_is_a_truncation_and_neither_crash_nor_success():
    env = BlendLunarLander(max_steps=5)
    env.reset(seed=0)
    for _ in range(5):
        _, _, terminated, truncated, info = env.step(3)
    assert truncated and not terminated and info["outcome"] == "timeout"


def test_bad_action_and_bad_settings_are_one_line_errors():
    env = BlendLunarLander()
    env.reset(seed=0)
    with pytest.raises(BlendbenchError, match="action 6 is not allowed"):
        env.step(6)
    with pytest.raises(BlendbenchError, match="throttle=0.3"):
        BlendLunarLander(throttle=0.3)
