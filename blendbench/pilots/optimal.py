"""The `optimal` pilot: gymnasium's heuristic lander, aimed at the pad."""

from types import SimpleNamespace

import numpy as np
from gymnasium.envs.box2d.lunar_lander import heuristic

from blendbench.pilots.base import Pilot, register_pilot

_CONTINUOUS_ENV = SimpleNamespace(unwrapped=SimpleNamespace(continuous=True))


@register_pilot("optimal")
class OptimalPilot(Pilot):
    """Sees the pad and flies to it.

    gymnasium's `heuristic` steers towards x = 0; this pilot feeds it the lander's
    x relative to the pad (observation[0] - observation[8]), so the same controller
    hovers over and descends onto the pad. Its continuous command [main, lateral]
    becomes one of the 6 actions: main engine on when `main > main_threshold`,
    steering when `|lateral| > steer_deadband`. The defaults (-0.5, 0.5) land on
    the pad in 197 of 200 seeded episodes (seeds 100-299, `tests/test_pilots.py`
    checks a smaller sample); gymnasium's own split of the main range (0.0) lands
    in only about 78%, because the fixed 87.5% throttle then fires too late.
    It is deterministic.
    """

    def __init__(self, main_threshold: float = -0.5, steer_deadband: float = 0.5):
        super().__init__()
        self.main_threshold = main_threshold
        self.steer_deadband = steer_deadband

    def act(self, observation):
        state = np.array(observation[:8], dtype=np.float64)
        state[0] -= observation[8]
        main_cmd, lateral_cmd = heuristic(_CONTINUOUS_ENV, state)
        main = 1 if main_cmd > self.main_threshold else 0
        steer = 1 if lateral_cmd < -self.steer_deadband else 2 if lateral_cmd > self.steer_deadband else 0
        return 3 * main + steer

    @classmethod
    def act_many(cls, pilots, observations):
        """gymnasium's heuristic, the same arithmetic written for N rows at once (tested equal to `act`)."""
        s = np.array(observations[:, :8], dtype=np.float64)
        s[:, 0] -= observations[:, 8]
        x, y, vx, vy, angle, spin, leg_l, leg_r = s.T
        angle_targ = np.clip(x * 0.5 + vx * 1.0, -0.4, 0.4)
        angle_todo = (angle_targ - angle) * 0.5 - spin * 1.0
        hover_todo = (0.55 * np.abs(x) - y) * 0.5 - vy * 0.5
        contact = (leg_l != 0) | (leg_r != 0)
        angle_todo = np.where(contact, 0.0, angle_todo)
        hover_todo = np.where(contact, -vy * 0.5, hover_todo)
        main_cmd = np.clip(hover_todo * 20 - 1, -1, 1)
        lateral_cmd = np.clip(-angle_todo * 20, -1, 1)
        main_threshold = np.array([p.main_threshold for p in pilots])
        deadband = np.array([p.steer_deadband for p in pilots])
        steer = np.where(lateral_cmd < -deadband, 1, np.where(lateral_cmd > deadband, 2, 0))
        return 3 * (main_cmd > main_threshold) + steer
