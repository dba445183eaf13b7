"""blendbench's own lander step against gymnasium's, the reference: bit-identical on seeded flights.

The reference lander is a `BlendLunarLander` (same terrain, pad and reset) stepped by
gymnasium's own `LunarLander.step` in continuous mode with the fixed-throttle
command of each action; its reward and outcome are the paper's, computed here
from gymnasium's observation. The owned step must give the same observation
bytes, the same reward floats and the same terminations: bit-identical, not
within a tolerance, because both do the same IEEE double arithmetic in the same
order before Box2D's float32 world step, which is deterministic given the same
bodies made in the same order.
"""

import math

import numpy as np
import pytest
from gymnasium.envs.box2d.lunar_lander import LunarLander

from blendbench.envs.lander_step import step_landers
from blendbench.envs.lunar_lander import BlendLunarLander
from blendbench.pilots import OptimalPilot

FLIGHTS = 100  # per terrain: 200 in all
STEPS = 120


def reference_step(env: BlendLunarLander, action: int):
    """gymnasium's continuous-mode step on `env`, then the paper's reward and outcome."""
    state, _, terminated, _, _ = LunarLander.step(env, env.continuous_command(action))
    obs = np.append(state, np.float32(env.pad_x))
    x, y, vx, vy, angle, _, leg_l, leg_r, pad_x = obs.tolist()
    distance = abs(y) if env.flat else math.hypot(x - pad_x, y)
    potential = -100 * distance - 100 * math.hypot(vx, vy) - 100 * abs(angle) + 10 * leg_l + 10 * leg_r
    reward = potential - env.last_shaping - env.fuel_cost[action]
    env.last_shaping = potential
    env.steps += 1
    crashed = env.game_over or abs(x) >= 1.0
    if crashed or terminated:
        return obs, (-100.0 if crashed else 100.0), True, False, {"outcome": "crash" if crashed else "success", "on_pad": not crashed and env.over_pad()}
    if env.steps >= env.max_steps:
        return obs, reward, False, True, {"outcome": "timeout", "on_pad": False}
    return obs, reward, False, False, {}


def fly_both(seed: int, flat: bool, choose, render_mode=None, max_steps=STEPS) -> int:
    """Fly the owned and the reference lander side by side; assert every step is the same; the steps flown."""
    owned = BlendLunarLander(flat=flat, max_steps=max_steps, render_mode=render_mode)
    reference = BlendLunarLander(flat=flat, max_steps=max_steps)
    obs, _ = owned.reset(seed=seed)
    ref_obs, _ = reference.reset(seed=seed)
    assert obs.tobytes() == ref_obs.tobytes()
    for t in range(max_steps):
        action = choose(t, obs)
        got = owned.step(action)
        want = reference_step(reference, action)
        assert got[0].tobytes() == want[0].tobytes(), f"seed {seed} step {t}: observation"
        assert got[1:] == want[1:], f"seed {seed} step {t}: reward / terminated / truncated / info"
        obs = got[0]
        if got[2] or got[3]:
            return t + 1
    return max_steps


@pytest.mark.parametrize("flat", [False, True])
def test_owned_step_is_gymnasiums_on_seeded_random_flights(flat):
    steps = 0
    for seed in range(FLIGHTS):
        rng = np.random.default_rng([seed, flat])
        p_main = rng.uniform(0.3, 0.8)  # from falling fast to hovering: crashes, flights off screen, timeouts
        actions = 3 * (rng.random(STEPS) < p_main) + rng.integers(0, 3, STEPS)
        steps += fly_both(seed, flat, lambda t, obs: int(actions[t]))
    assert steps > 40 * FLIGHTS


@pytest.mark.parametrize("flat", [False, True])
def test_owned_step_is_gymnasiums_on_landings(flat):
    """The optimal pilot's flights: legs in contact for many steps, and the lander coming to rest."""
    pilot = OptimalPilot()
    for seed in range(4):
        assert fly_both(seed, flat, lambda t, obs: pilot.act(obs), max_steps=1000) < 1000


def test_exhaust_particles_do_not_change_the_landers_floats():
    """A rendering lander also makes particle bodies in its world; the lander's floats stay the same."""
    rng = np.random.default_rng(7)
    actions = 3 * (rng.random(STEPS) < 0.6) + rng.integers(0, 3, STEPS)
    for seed in range(5):
        fly_both(seed, False, lambda t, obs: int(actions[t]), render_mode="rgb_array")


def test_a_batch_of_landers_steps_as_each_alone():
    alone = [BlendLunarLander() for _ in range(3)]
    batch = [BlendLunarLander() for _ in range(3)]
    for i, (a, b) in enumerate(zip(alone, batch)):
        a.reset(seed=i)
        b.reset(seed=i)
    for action in [3, 4, 5, 0, 1, 2] * 5:
        obs, rewards, *_ = step_landers(batch, [action] * 3)
        for i, env in enumerate(alone):
            out = env.step(action)
            assert out[0].tobytes() == obs[i].tobytes() and out[1] == rewards[i]


@pytest.mark.parametrize("steps", [7, 128, 300])  # within the first block of dispersion values, at its end, past it
def test_an_unseeded_reset_draws_on_as_gymnasiums_would(steps):
    """Dispersion comes in blocks; the next unseeded reset still sees the generator where per-step draws leave it."""
    owned, reference = BlendLunarLander(), BlendLunarLander()
    owned.reset(seed=3)
    reference.reset(seed=3)
    for _ in range(steps):
        owned.step(4)
        reference_step(reference, 4)
    assert owned.reset()[0].tobytes() == reference.reset()[0].tobytes()
    assert np.array_equal(owned.terrain(), reference.terrain())
