"""The `optimal` pilot: gymnasium's heuristic lander, aimed at the pad."""

import numpy as np

from blendbench.pilots.base import Pilot, register_pilot


def heuristic_command(x, y, vx, vy, angle, spin, leg_l, leg_r) -> tuple[float, float]:
    """gymnasium's `heuristic` in continuous mode, `[main, lateral]` in [-1, 1], on Python floats.

    The same arithmetic in the same order (min/max for its clipping), so the same
    values come out (`tests/test_batched.py` checks it against gymnasium's); on
    floats it takes about 1 µs, against about 5 µs for gymnasium's numpy version.
    """
    angle_targ = min(max(x * 0.5 + vx * 1.0, -0.4), 0.4)  # tilt towards the pad, at most 0.4 rad
    angle_todo = (angle_targ - angle) * 0.5 - spin * 1.0
    hover_todo = (0.55 * abs(x) - y) * 0.5 - vy * 0.5  # hold a height that shrinks as the pad comes under
    if leg_l or leg_r:  # a leg is down: stop steering, only brake the fall
        angle_todo = 0.0
        hover_todo = -vy * 0.5
    return min(max(hover_todo * 20 - 1, -1.0), 1.0), min(max(-angle_todo * 20, -1.0), 1.0)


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

    @classmethod
    def act_batch(cls, pilots, observations):
        """Row by row on Python floats: up to a few dozen rows, faster than numpy on whole columns."""
        return np.array([p._act(row) for p, row in zip(pilots, np.asarray(observations).tolist())], dtype=np.int64)

    def _act(self, state: list[float]) -> int:
        """The action for the 9 observation values, as floats."""
        x, y, vx, vy, angle, spin, leg_l, leg_r, pad_x = state
        main_cmd, lateral_cmd = heuristic_command(x - pad_x, y, vx, vy, angle, spin, leg_l, leg_r)
        main = 1 if main_cmd > self.main_threshold else 0
        steer = 1 if lateral_cmd < -self.steer_deadband else 2 if lateral_cmd > self.steer_deadband else 0
        return 3 * main + steer
