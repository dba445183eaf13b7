"""The lander's step, owned by blendbench and batched over landers.

One call steps N landers (`BlendLunarLander`s or reachers, each with its own
Box2D world) by one action each (a 6-way action or a continuous command). Written from the physics of gymnasium's Lunar Lander,
which stays the reference (`tests/test_lander_equivalence.py` holds the two
bit-identical on seeded random flights over both terrains):

1. **Engines.** Each step draws two dispersion values u0, u1 ~ U(-1, 1)/SCALE
   from the lander's `np_random`, fired or not. The main engine pushes along the
   lander's axis from a point 4/SCALE below its centre, shifted by the
   dispersion; the side engine pushes sideways from a point SIDE_ENGINE_AWAY to
   the fired side and SIDE_ENGINE_HEIGHT up. Each is one linear impulse on the
   lander at that point, scaled by the engine's power: for a discrete action
   the fixed throttle of Reddy's code (main (throttle + 1)/2, side throttle),
   for a continuous command gymnasium's map (`BlendLunarLander.engines`).
2. **Box2D's world step** at 50 FPS, 180 velocity and 60 position iterations.
3. **Observation**: position relative to the pad's height, velocity and spin
   in the viewport's units, angle, leg contacts, the pad's x; rounded to float32
   for all lanes in one numpy call.
4. **Reward and outcome**, the task's (`end_of_step`: the lander's in
   `lunar_lander.py`, the paper's Eq. 2; the reacher's in `lunar_reacher.py`).

**Exhaust particles** are Box2D bodies that only the renderer draws. They are
made only for a lander with a `render_mode` (as in gymnasium), so evaluation and
training worlds hold the lander, its legs and the ground alone. A particle
collides only with the ground, which is static, so it never joins the lander's
island: with or without them the lander's floats are the same, bit for bit
(checked by the equivalence test).

**Dispersion draws** come in blocks (`DispersionStream`): one numpy call per 128
steps instead of two a step, the same values (numpy's `uniform` with a size
draws the same doubles as one call per value), and the generator is put back
where per-step draws would have left it before anything else draws from it.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from gymnasium.envs.box2d.lunar_lander import (
    FPS,
    LEG_DOWN,
    MAIN_ENGINE_POWER,
    MAIN_ENGINE_Y_LOCATION,
    SCALE,
    SIDE_ENGINE_AWAY,
    SIDE_ENGINE_HEIGHT,
    SIDE_ENGINE_POWER,
    VIEWPORT_H,
    VIEWPORT_W,
)

if TYPE_CHECKING:
    from blendbench.envs.lunar_lander import BlendLunarLander

TIME_STEP = 1.0 / FPS
VELOCITY_ITERATIONS, POSITION_ITERATIONS = 6 * 30, 2 * 30
MAIN_OFFSET = MAIN_ENGINE_Y_LOCATION / SCALE  # the main engine's nozzle below the centre
SIDE_OFFSET = SIDE_ENGINE_AWAY / SCALE
HALF_W = VIEWPORT_W / SCALE / 2
HALF_H = VIEWPORT_H / SCALE / 2
DIRECTION_OF = (0.0, -1.0, 1.0, 0.0, -1.0, 1.0)  # action -> side engine: none, left (-1), right (+1)
BLOCK = 256  # dispersion values drawn at once (128 steps)


class DispersionStream:
    """A lander's dispersion values, drawn from its `np_random` in blocks.

    `take2()` gives the next two. `sync()` leaves the generator exactly where two
    scalar draws a step would have: call it before anything else draws from it
    (an unseeded reset draws the next terrain from the same generator).
    """

    def __init__(self, rng: np.random.Generator):
        self.rng = rng
        self._saved = None
        self._values: list[float] = []
        self._next = 0

    def take2(self) -> tuple[float, float]:
        i = self._next
        if i + 2 > len(self._values):  # the block is used up: the generator stands where per-step draws would leave it
            self._saved = self.rng.bit_generator.state
            self._values = self.rng.uniform(-1.0, 1.0, BLOCK).tolist()
            i = 0
        self._next = i + 2
        return self._values[i], self._values[i + 1]

    def sync(self) -> None:
        """Put the generator where the values taken so far leave it."""
        if self._saved is not None:
            self.rng.bit_generator.state = self._saved
            if self._next:
                self.rng.uniform(-1.0, 1.0, self._next)
        self._saved, self._values, self._next = None, [], 0


def fire_engines(env: BlendLunarLander, m_power: float, direction: float, s_power: float) -> None:
    """Apply the engines' impulses (`BlendLunarLander.engines`) to `env`'s lander (and, when it renders, make their particles)."""
    u0, u1 = env.dispersion.take2()
    if not (m_power or direction):
        return
    body = env.lander
    sin, cos = math.sin(body.angle), math.cos(body.angle)
    d0, d1 = u0 / SCALE, u1 / SCALE
    position = body.position
    x, y = position.x, position.y
    if m_power:
        along = MAIN_OFFSET + 2 * d0
        ox = sin * along - cos * d1
        oy = -cos * along - sin * d1
        _push(env, body, ox, oy, (x + ox, y + oy), MAIN_ENGINE_POWER, m_power, 3.5)
    if direction:
        across = 3 * d1 + direction * SIDE_OFFSET
        ox = sin * d0 - cos * across
        oy = -cos * d0 - sin * across
        point = (x + ox - sin * 17 / SCALE, y + oy + cos * SIDE_ENGINE_HEIGHT / SCALE)
        _push(env, body, ox, oy, point, SIDE_ENGINE_POWER, s_power, 0.7)


def _push(env, body, ox: float, oy: float, point, engine: float, power: float, particle_mass: float) -> None:
    """The impulse -(ox, oy) * engine * power on the lander at `point`; its mirror image on a new particle when rendering.

    (Multiplied left to right, as the reference does, so the float32 impulse Box2D receives is the same.)
    """
    if env.render_mode is not None:
        particle = env._create_particle(particle_mass, point[0], point[1], power)
        particle.ApplyLinearImpulse((ox * engine * power, oy * engine * power), point, True)
    body.ApplyLinearImpulse((-ox * engine * power, -oy * engine * power), point, True)


def step_landers(envs: list[BlendLunarLander], actions: list):
    """Step each env of `envs` by its action: `(observations (N, d) float32, rewards, terminated, truncated, infos)`.

    An action is an int 0..5, or a `(main, lateral)` pair for a continuous lander.
    `infos[i]` is `{}` unless lane i's episode ended: then `outcome` and `on_pad`.
    """
    rows, fuels = [], []
    for env, action in zip(envs, actions):
        m_power, direction, s_power = env.engines(action)
        fire_engines(env, m_power, direction, s_power)
        env.world.Step(TIME_STEP, VELOCITY_ITERATIONS, POSITION_ITERATIONS)
        rows.append(_state(env))
        fuels.append(env.fuel(action, m_power, s_power))
    obs = np.array(rows, dtype=np.float32)  # the float32 rounding of all lanes at once
    rewards, terminated, truncated, infos = zip(*[env.end_of_step(row, fuel) for env, row, fuel in zip(envs, obs.tolist(), fuels)])
    return obs, list(rewards), list(terminated), list(truncated), list(infos)


def _state(env: BlendLunarLander) -> tuple[float, ...]:
    """The observation values, in doubles: position relative to the pad's height and velocity in the
    viewport's half-sizes (velocity per frame), angle, spin (x20 per frame), leg contacts, then the goal's
    (the pad's x; the reacher's target x, y).

    (Python floats: at up to a few dozen lanes, faster than numpy on the columns; the same doubles.)
    """
    body = env.lander
    position, velocity = body.position, body.linearVelocity
    return (
        (position.x - HALF_W) / HALF_W,
        (position.y - (env.helipad_y + LEG_DOWN / SCALE)) / HALF_H,
        velocity.x * HALF_W / FPS,
        velocity.y * HALF_H / FPS,
        body.angle,
        20.0 * body.angularVelocity / FPS,
        1.0 if env.legs[0].ground_contact else 0.0,
        1.0 if env.legs[1].ground_contact else 0.0,
        *env.goal_obs,
    )


def shaping(flat: bool, x: float, y: float, vx: float, vy: float, angle: float, leg_l: float, leg_r: float, pad_x: float) -> float:
    """The paper's Eq. 2 potential; on the flat variant the distance term is |y| alone."""
    distance = abs(y) if flat else math.hypot(x - pad_x, y)
    return -100 * distance - 100 * math.hypot(vx, vy) - 100 * abs(angle) + 10 * leg_l + 10 * leg_r
