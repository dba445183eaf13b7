"""# Lunar Reacher (`blendbench/LunarReacher-v0`, `blendbench/LunarReacherContinuous-v0`)

The second task of diffusion shared autonomy (Yoneda et al. 2023): the same
lander, engines and terrain as `blendbench/LunarLander-v0`, but the goal is a
circle in the sky, hidden from the copilot. Facts read from their code:
`shared/reference/lunar-reacher.md`.

| | |
|---|---|
| Creation | `gymnasium.make("blendbench/LunarReacher-v0")`, or `...ReacherContinuous-v0` (`Box(2)` commands) |
| Actions | `Discrete(6)` as the lander's, or `Box(2)`: gymnasium's continuous `[main, lateral]` |
| Observation | `Box(10)`: gymnasium's 8 values, then the target's normalised x and y |
| Episode end | the target reached (success), a crash or leaving the screen, or `max_steps` (truncation) |
| Outcomes | `info["outcome"]`: `success` (reached), `crash`, `timeout`; `info["on_pad"]` is always False |

**Target.** A circle of radius 25 px (25/30 world units), drawn each episode
from the env's seeded RNG after the terrain: x uniform in [r, W/2 - r], moved
right by W/2 when it falls at or beyond W/4, so the target is in the left or
right quarter of the screen; y uniform in [H/2 + r, H - r], the upper half.
Its observation values are normalised as the lander's own position.

**Reward.** `shaping = -200*|p - target| - 100*|v| - 100*|angle| + 10*leg_l + 10*leg_r`
(normalised coordinates: the lander's distance term doubled), `r = shaping -
previous shaping - engine costs`. Reaching the target (the lander's centre
within the radius) replaces the step's reward with +100 (`scoring=blendbench`,
blendbench's end rewards) or +1000 (`scoring=yoneda`, their code's); a crash
(body contact, or |x| >= 1) with -100. Coming to rest on the ground ends
nothing: the engines wake the lander again. As on the lander, `|x| >= 1` and the
shaping are computed from the float32 observation (`lunar_lander.py`).
"""

from __future__ import annotations

import math

import numpy as np
from gymnasium.envs.box2d.lunar_lander import SCALE, VIEWPORT_H, VIEWPORT_W

from blendbench.envs.lunar_lander import BlendLunarLander

TARGET_RADIUS = 25 / SCALE  # world units
TARGET_COLOUR = (80, 220, 120)
_W = VIEWPORT_W / SCALE
_H = VIEWPORT_H / SCALE


class BlendLunarReacher(BlendLunarLander):
    """The lander with a hidden target in the sky instead of the pad as the goal."""

    GOAL_NAMES = ("target_x", "target_y")
    GOAL_BOUNDS = ((-1.0, 1.0), (0.0, 1.5))  # the target's normalised y lies in about [0.54, 1.29]

    def _draw_goal(self) -> None:
        r = TARGET_RADIUS
        x = self.np_random.uniform(r, _W / 2 - r)
        if x >= _W / 4:
            x += _W / 2
        y = self.np_random.uniform(_H / 2 + r, _H - r)
        self.target = (float(x), float(y))  # world units
        self.goal_obs = (float(self.world_to_obs_x(x)), float(self.world_to_obs_y(y)))

    def goal_info(self) -> dict:
        return {"target": self.goal_obs}

    def render(self):
        """gymnasium's picture with the target drawn on it (a ring; `rgb_array` mode, the one the keyboard pilot shows)."""
        frame = super().render()
        if self.render_mode != "rgb_array" or frame is None:
            return frame
        height, width = frame.shape[:2]
        rows, cols = np.ogrid[:height, :width]
        cx, cy = self.target[0] * SCALE, VIEWPORT_H - self.target[1] * SCALE  # pixels, y down
        distance = np.hypot(cols - cx, rows - cy)
        frame[(distance <= TARGET_RADIUS * SCALE) & (distance >= TARGET_RADIUS * SCALE - 3)] = TARGET_COLOUR
        return frame

    def pad_bounds(self) -> tuple[float, float]:
        """The reacher has no pad goal: (nan, nan)."""
        return math.nan, math.nan

    def shaping(self, x, y, vx, vy, angle, spin, leg_l, leg_r, target_x, target_y) -> float:
        return -200 * math.hypot(x - target_x, y - target_y) - 100 * math.hypot(vx, vy) - 100 * abs(angle) + 10 * leg_l + 10 * leg_r

    def reached(self) -> bool:
        """True when the lander's centre is inside the target circle."""
        position = self.lander.position
        return math.hypot(position.x - self.target[0], position.y - self.target[1]) <= TARGET_RADIUS

    def end_of_step(self, row: list[float], fuel: float):
        reward = self.shaped_reward(row, fuel)
        if self.game_over or abs(row[0]) >= 1.0:
            return self.crash_reward, True, False, {"outcome": "crash", "on_pad": False}
        if self.reached():
            return self.success_reward, True, False, {"outcome": "success", "on_pad": False}
        if self.steps >= self.max_steps:
            return reward, False, True, {"outcome": "timeout", "on_pad": False}
        return reward, False, False, {}

    @staticmethod
    def radius_in_obs() -> tuple[float, float]:
        """The target's radius in normalised x and y units (the axes are scaled differently)."""
        return TARGET_RADIUS / (_W / 2), TARGET_RADIUS / (_H / 2)
