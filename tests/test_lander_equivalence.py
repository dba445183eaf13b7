"""blendbench's own lander step against gymnasium's, the reference: bit-identical on seeded flights.

The reference lander is a lander of the same task (same terrain, goal and reset) stepped
by gymnasium's own `LunarLander.step` in continuous mode: with the fixed-throttle command
of each action on a discrete task, with the command itself on a continuous one. Its
reward and outcome are the task's, computed here from gymnasium's observation (the
paper's Eq. 2 on the lander, the reacher's doubled distance term and its target). The
owned step must give the same observation bytes, the same reward floats and the same
terminations: bit-identical, not within a tolerance, because both do the same IEEE double
arithmetic in the same order before Box2D's float32 world step, which is deterministic
given the same bodies made in the same order.

That reference reuses the task's reset, reward and end. The last tests hold them to gymnasium's own code wherever
blendbench means them to be gymnasium's (the centre pad's terrain, reward and termination), and pin each departure
`lunar_lander.py` documents (the left edge's smoothing, a crash on the step of coming to rest, the float32
observation under the reward), and `scoring=yoneda`'s end rewards.
"""

import math

import numpy as np
import pytest
from gymnasium.envs.box2d.lunar_lander import SCALE, VIEWPORT_H, LunarLander
from gymnasium.utils import seeding

from blendbench.envs.lander_step import step_landers
from blendbench.envs.landers import make_lander
from blendbench.envs.lunar_lander import CHUNKS, BlendLunarLander
from blendbench.envs.lunar_reacher import TARGET_RADIUS, BlendLunarReacher
from blendbench.pilots import OptimalPilot
from blendbench.pilots.optimal import heuristic_command

FLIGHTS = 100  # per terrain: 200 in all
STEPS = 120


def gymnasium_powers(command) -> tuple[float, float]:
    """(main power, side power) of a continuous command, by gymnasium's continuous-mode formulas (0 when off)."""
    main, lateral = np.clip(np.asarray(command, dtype=np.float64), -1.0, 1.0)
    m_power = (np.clip(main, 0.0, 1.0) + 1.0) * 0.5 if main > 0.0 else 0.0
    s_power = np.clip(np.abs(lateral), 0.5, 1.0) if np.abs(lateral) > 0.5 else 0.0
    return float(m_power), float(s_power)


def reference_step(env: BlendLunarLander, action):
    """gymnasium's continuous-mode step on `env`, then the task's reward and outcome."""
    if env.continuous_actions:
        command = np.asarray(action, dtype=np.float64)
        m_power, s_power = gymnasium_powers(command)
        fuel = 0.30 * m_power + 0.03 * s_power
    else:
        command, fuel = env.continuous_command(action), env.fuel_cost[action]
    state, _, terminated, _, _ = LunarLander.step(env, command)
    obs = np.append(state, np.array(env.goal_obs, dtype=np.float32))
    if isinstance(env, BlendLunarReacher):
        return _reacher_end(env, obs, fuel)
    x, y, vx, vy, angle, _, leg_l, leg_r, pad_x = obs.tolist()
    distance = abs(y) if env.flat else math.hypot(x - pad_x, y)
    potential = -100 * distance - 100 * math.hypot(vx, vy) - 100 * abs(angle) + 10 * leg_l + 10 * leg_r
    reward = potential - env.last_shaping - fuel
    env.last_shaping = potential
    env.steps += 1
    crashed = env.game_over or abs(x) >= 1.0
    if crashed or terminated:
        return obs, (-100.0 if crashed else 100.0), True, False, {"outcome": "crash" if crashed else "success", "on_pad": not crashed and env.over_pad()}
    if env.steps >= env.max_steps:
        return obs, reward, False, True, {"outcome": "timeout", "on_pad": False}
    return obs, reward, False, False, {}


def _reacher_end(env: BlendLunarReacher, obs: np.ndarray, fuel: float):
    """The reacher's reward and outcome (lunar-reacher.md): coming to rest ends nothing; reaching the target is success."""
    x, y, vx, vy, angle, _, leg_l, leg_r, target_x, target_y = obs.tolist()
    potential = -200 * math.hypot(x - target_x, y - target_y) - 100 * math.hypot(vx, vy) - 100 * abs(angle) + 10 * leg_l + 10 * leg_r
    reward = potential - env.last_shaping - fuel
    env.last_shaping = potential
    env.steps += 1
    position = env.lander.position
    if env.game_over or abs(x) >= 1.0:
        return obs, -100.0, True, False, {"outcome": "crash", "on_pad": False}
    if math.hypot(position.x - env.target[0], position.y - env.target[1]) <= TARGET_RADIUS:
        return obs, 100.0, True, False, {"outcome": "success", "on_pad": False}
    if env.steps >= env.max_steps:
        return obs, reward, False, True, {"outcome": "timeout", "on_pad": False}
    return obs, reward, False, False, {}


def fly_both(seed: int, choose, render_mode=None, max_steps=STEPS, task="lunarlander", outcomes: list | None = None, **settings) -> int:
    """Fly the owned and the reference lander of `task` side by side; assert every step is the same; the steps flown.

    `outcomes`, if given, gets the flight's outcome appended.
    """
    owned = make_lander(task, max_steps=max_steps, render_mode=render_mode, **settings)
    reference = make_lander(task, max_steps=max_steps, **settings)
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
            if outcomes is not None:
                outcomes.append(got[4]["outcome"])
            return t + 1
    return max_steps


@pytest.mark.parametrize("flat", [False, True])
def test_owned_step_is_gymnasiums_on_seeded_random_flights(flat):
    steps = 0
    for seed in range(FLIGHTS):
        rng = np.random.default_rng([seed, flat])
        p_main = rng.uniform(0.3, 0.8)  # from falling fast to hovering: crashes, flights off screen, timeouts
        actions = 3 * (rng.random(STEPS) < p_main) + rng.integers(0, 3, STEPS)
        steps += fly_both(seed, lambda t, obs: int(actions[t]), flat=flat)
    assert steps > 40 * FLIGHTS


@pytest.mark.parametrize("flat", [False, True])
def test_owned_step_is_gymnasiums_on_landings(flat):
    """The optimal pilot's flights: legs in contact for many steps, and the lander coming to rest."""
    pilot = OptimalPilot()
    for seed in range(4):
        assert fly_both(seed, lambda t, obs: pilot.act(obs), max_steps=1000, flat=flat) < 1000


# -- continuous commands, and the reacher ---------------------------------------------

EDGE_MAIN = np.array([0.0, np.nextafter(np.float32(0), np.float32(1)), -1.0, 1.0], dtype=np.float32)  # off, barely on, the ends
EDGE_LATERAL = np.array([0.5, np.nextafter(np.float32(0.5), np.float32(1)), 1.0, 0.0], dtype=np.float32)  # off, barely on, full, none


def random_commands(rng: np.random.Generator, steps: int) -> np.ndarray:
    """(steps, 2) float32 [main, lateral] commands that cross both engines' thresholds often.

    Main is on (> 0) in a share of the steps that ranges from falling fast to hovering,
    |lateral| is spread over [0.3, 1] around the side engines' 0.5, and about one value in
    eight is exactly on a threshold, just past it, or at an end of the range.
    """
    on = rng.random(steps) < rng.uniform(0.3, 0.8)
    main = np.where(on, rng.uniform(0.0, 1.0, steps), rng.uniform(-1.0, 0.0, steps))
    lateral = rng.choice([-1.0, 1.0], steps) * rng.uniform(0.3, 1.0, steps)
    edge_main, edge_lateral = rng.random(steps) < 0.125, rng.random(steps) < 0.125
    main[edge_main] = rng.choice(EDGE_MAIN, edge_main.sum())
    lateral[edge_lateral] = rng.choice([-1.0, 1.0], edge_lateral.sum()) * rng.choice(EDGE_LATERAL, edge_lateral.sum())
    return np.stack([main, lateral], axis=1).astype(np.float32)


@pytest.mark.parametrize("flat", [False, True])
def test_owned_continuous_step_is_gymnasiums_on_seeded_random_flights(flat):
    steps = 0
    for seed in range(FLIGHTS):
        commands = random_commands(np.random.default_rng([seed, flat, 2]), STEPS)
        steps += fly_both(seed, lambda t, obs: commands[t], task="lunarlander_continuous", flat=flat)
    assert steps > 40 * FLIGHTS


def test_owned_continuous_step_is_gymnasiums_on_landings():
    """gymnasium's heuristic in continuous mode, aimed at the pad: legs in contact, and the lander coming to rest."""
    def choose(t, obs):
        x, *rest, pad_x = obs.tolist()
        return np.array(heuristic_command(x - pad_x, *rest), dtype=np.float32)  # the action space's float32, as an agent gives it

    for seed in range(4):
        assert fly_both(seed, choose, max_steps=1000, task="lunarlander_continuous") < 1000


@pytest.mark.parametrize("task", ["lunarreacher", "lunarreacher_continuous"])
def test_the_reachers_step_is_gymnasiums_lander_physics_on_seeded_random_flights(task):
    """The reacher flies the lander's physics (observations[:8] are gymnasium's), with its own goal, reward and end."""
    outcomes = []
    for seed in range(FLIGHTS // 2):
        rng = np.random.default_rng([seed, 3])
        if task.endswith("continuous"):
            commands = random_commands(rng, STEPS)
            outcomes.append(fly_both(seed, lambda t, obs: commands[t], task=task))
        else:
            actions = 3 * (rng.random(STEPS) < rng.uniform(0.3, 0.8)) + rng.integers(0, 3, STEPS)
            outcomes.append(fly_both(seed, lambda t, obs: int(actions[t]), task=task))
    assert sum(outcomes) > 40 * len(outcomes) and STEPS in outcomes  # crashes, and flights to the time limit


@pytest.mark.parametrize("task", ["lunarreacher", "lunarreacher_continuous"])
def test_the_reachers_step_is_gymnasiums_on_flights_that_reach_the_target(task):
    """gymnasium's heuristic aimed at the target (the 6-way action as the optimal pilot splits it): each flight succeeds."""
    def choose(t, obs):
        x, y, vx, vy, angle, spin, leg_l, leg_r, target_x, target_y = obs.tolist()
        main, lateral = heuristic_command(x - target_x, y - target_y, vx, vy, angle, spin, leg_l, leg_r)
        return np.array((main, lateral), dtype=np.float32) if task.endswith("continuous") else 3 * (main > -0.5) + (1 if lateral < -0.5 else 2 if lateral > 0.5 else 0)

    outcomes = []
    for seed in range(3):
        assert fly_both(seed, choose, max_steps=1000, task=task, outcomes=outcomes) < 1000
    assert outcomes.count("success") == 3


def test_a_reacher_with_the_landers_generator_flies_the_landers_floats():
    """Same terrain, same start, same dispersion values: the reacher's first 8 values are the lander's, bit for bit."""
    lander, reacher = make_lander("lunarlander_continuous"), make_lander("lunarreacher_continuous")
    lander_obs, _ = lander.reset(seed=5)
    reacher_obs, _ = reacher.reset(seed=5)
    reacher.dispersion.rng.bit_generator.state = lander.dispersion.rng.bit_generator.state  # the target's two draws undone
    assert lander_obs[:8].tobytes() == reacher_obs[:8].tobytes() and reacher_obs[8:].tolist() == list(np.float32(reacher.goal_obs))
    for command in random_commands(np.random.default_rng(5), 60):
        a, b = lander.step(command), reacher.step(command)
        assert a[0][:8].tobytes() == b[0][:8].tobytes()
        if a[2] or b[2]:
            break


def test_exhaust_particles_do_not_change_the_landers_floats():
    """A rendering lander also makes particle bodies in its world; the lander's floats stay the same."""
    rng = np.random.default_rng(7)
    actions = 3 * (rng.random(STEPS) < 0.6) + rng.integers(0, 3, STEPS)
    for seed in range(5):
        fly_both(seed, lambda t, obs: int(actions[t]), render_mode="rgb_array")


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


# -- against gymnasium's own reset, reward and termination --------------------------------------
# The tests above hold the owned step to gymnasium's physics, with the task's own reward and end. Where blendbench
# means its reset, reward and end to be gymnasium's (the centre pad, the uneven terrain), these hold them to
# gymnasium's own code, and pin the departures `lunar_lander.py` documents.


def centre_pad_seeds(n: int) -> list[int]:
    """The first n seeds whose pad is gymnasium's (the centre chunk)."""
    seeds, seed = [], 0
    while len(seeds) < n:
        env = BlendLunarLander()
        env.reset(seed=seed)
        seeds += [seed] if env.pad_chunk == CHUNKS // 2 else []
        seed += 1
    return seeds


def test_the_terrain_is_gymnasiums_own_smoothing_but_for_the_left_edge():
    """The same heights smoothed by gymnasium's reset and by blendbench's: equal but at x = 0, where gymnasium wraps
    round to the last height (`height[-1]`) and blendbench repeats the first (the departure documented)."""
    for seed in range(20):
        reference = LunarLander()
        reference.reset(seed=seed)
        theirs = np.array([p[0][1] for p in reference.sky_polys] + [reference.sky_polys[-1][1][1]])
        env = BlendLunarLander()
        env.reset(seed=seed)
        env.np_random, _ = seeding.np_random(seed)  # the generator gymnasium's reset draws its heights from first
        env.pad_chunk = CHUNKS // 2
        ours = env._terrain_heights()[:CHUNKS]
        assert ours[1:].tolist() == theirs[1:].tolist()
        height = seeding.np_random(seed)[0].uniform(0, VIEWPORT_H / SCALE / 2, size=(CHUNKS + 1,))
        assert theirs[0] == pytest.approx(0.33 * (height[-1] + height[0] + height[1]))
        assert ours[0] == pytest.approx(0.33 * (2 * height[0] + height[1]))


def test_reward_and_termination_are_gymnasiums_own_on_the_centre_pad():
    """gymnasium's own step, reward and termination beside blendbench's, on random flights (crashes) and the optimal
    pilot's landings (rest): the same terminations and end rewards; each step's reward within 1e-4 (blendbench computes
    it from the float32 observation, gymnasium from doubles: 4.1e-5 at most on these flights)."""
    pilot, ends = OptimalPilot(), []
    for seed in centre_pad_seeds(12):
        rng = np.random.default_rng(seed)
        actions = 3 * (rng.random(1000) < rng.uniform(0.3, 0.8)) + rng.integers(0, 3, 1000)
        for choose in (lambda t, obs: int(actions[t]), lambda t, obs: pilot.act(obs)):
            owned, reference = BlendLunarLander(max_steps=1000), BlendLunarLander(max_steps=1000)
            obs, _ = owned.reset(seed=seed)
            reference.reset(seed=seed)
            for t in range(1000):
                action = choose(t, obs)
                obs, reward, terminated, _, info = owned.step(action)
                _, their_reward, their_terminated, _, _ = LunarLander.step(reference, owned.continuous_command(action))
                assert terminated == their_terminated, f"seed {seed} step {t}"
                if t:  # gymnasium's first step has no previous potential
                    assert reward == pytest.approx(their_reward, abs=1e-4), f"seed {seed} step {t}"
                if terminated:
                    assert reward == their_reward
                    ends.append(info["outcome"])
                    break
    assert {"crash", "success"} <= set(ends)


def test_a_crash_on_the_step_the_lander_comes_to_rest_is_a_crash_where_gymnasium_pays_100():
    """The departure documented: gymnasium's later `if` turns such a crash into +100; blendbench keeps it a crash."""
    seed, pilot = centre_pad_seeds(1)[0], OptimalPilot()
    probe = BlendLunarLander(max_steps=1000)
    obs, _ = probe.reset(seed=seed)
    actions = []
    while True:
        actions.append(pilot.act(obs))
        obs, _, terminated, _, info = probe.step(actions[-1])
        if terminated:
            break
    assert info["outcome"] == "success"
    owned, reference = BlendLunarLander(max_steps=1000), BlendLunarLander(max_steps=1000)
    owned.reset(seed=seed)
    reference.reset(seed=seed)
    for action in actions[:-1]:
        owned.step(action)
        LunarLander.step(reference, owned.continuous_command(action))
    owned.game_over = reference.game_over = True  # the body touches the ground on the step it falls asleep
    _, reward, terminated, _, info = owned.step(actions[-1])
    _, their_reward, their_terminated, _, _ = LunarLander.step(reference, owned.continuous_command(actions[-1]))
    assert (reward, terminated, info["outcome"]) == (-100.0, True, "crash")
    assert (their_reward, their_terminated) == (100, True) and not reference.lander.awake


def test_yoneda_scoring_pays_1000_at_rest_on_the_pad_and_no_bonus_elsewhere():
    """The same flights under both scorings: the same steps and outcomes; only the last reward differs, +1000 for
    resting on the pad, the step's own reward for resting off it (blendbench: +100 for both), -100 for a crash in both."""
    pilot, seen = OptimalPilot(), set()
    for seed in range(6):
        for flat, aim in ((False, 0.0), (True, 0.5)):  # on the pad; on the flat ground half a screen beside it
            flights = []
            for scoring in ("blendbench", "yoneda"):
                env = make_lander("lunarlander", max_steps=1000, flat=flat, scoring=scoring)
                obs, _ = env.reset(seed=seed)
                rewards = []
                while True:
                    target = obs.copy()
                    target[8] = np.clip(obs[8] + aim if obs[8] < 0 else obs[8] - aim, -1, 1)
                    obs, reward, terminated, truncated, info = env.step(pilot.act(target))
                    rewards.append(reward)
                    if terminated or truncated:
                        break
                flights.append((rewards, info))
            (ours, info), (yoneda, yoneda_info) = flights
            assert ours[:-1] == yoneda[:-1] and info == yoneda_info
            end = {"crash": (-100.0, -100.0), "timeout": (ours[-1], ours[-1])}.get(info["outcome"])
            if info["outcome"] == "success":
                end = (100.0, 1000.0) if info["on_pad"] else (100.0, yoneda[-1])
                assert info["on_pad"] or abs(yoneda[-1]) < 100
            assert (ours[-1], yoneda[-1]) == end
            seen.add((info["outcome"], info["on_pad"]))
    assert {("success", True), ("success", False)} <= seen
