"""The `optimal` pilot: gymnasium's heuristic lander, aimed at the goal (the pad, or the reacher's target)."""

import numpy as np

from blendbench.pilots.base import EVERY_TASK, Pilot, as_actions, register_pilot
from blendbench.settings import number_in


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


def reach_command(x, y, vx, vy, angle, spin) -> tuple[float, float]:
    """The heuristic aimed at a point (`x`, `y` relative to it): it tilts as towards the pad, holds the point's height, and has no leg branch."""
    angle_targ = min(max(x * 0.5 + vx * 1.0, -0.4), 0.4)
    angle_todo = (angle_targ - angle) * 0.5 - spin * 1.0
    hover_todo = -y * 0.5 - vy * 0.5
    return min(max(hover_todo * 20 - 1, -1.0), 1.0), min(max(-angle_todo * 20, -1.0), 1.0)


def pad_command(state: list[float]) -> tuple[float, float]:
    """The heuristic aimed at the pad: the lander's x relative to the pad's (`tasks.PAD`'s aim)."""
    x, y, vx, vy, angle, spin, leg_l, leg_r, pad_x = state
    return heuristic_command(x - pad_x, y, vx, vy, angle, spin, leg_l, leg_r)


def target_command(state: list[float]) -> tuple[float, float]:
    """The heuristic aimed at the target: its x and y relative to the target's (`tasks.TARGET`'s aim)."""
    x, y, vx, vy, angle, spin, _, _, target_x, target_y = state
    return reach_command(x - target_x, y - target_y, vx, vy, angle, spin)


@register_pilot("optimal")
class OptimalPilot(Pilot):
    """Sees the goal and flies to it, on every task.

    gymnasium's `heuristic` steers towards x = 0; this pilot feeds it the lander's
    x relative to the pad (observation[0] - observation[8]), so the same controller
    hovers over and descends onto the pad. On the reacher it aims at the target
    instead (x - target_x, and the target's y as the height to hold; `reach_command`).
    The aim is the task's (`Task.aim`): another package's task names its own.

    Discrete tasks: the command [main, lateral] becomes one of the 6 actions: main
    engine on when `main > main_threshold`, steering when `|lateral| > steer_deadband`.
    The defaults (-0.5, 0.5) land on the pad in 197 of 200 seeded episodes (seeds
    100-299, `tests/test_pilots.py` checks a smaller sample); gymnasium's own split
    of the main range (0.0) lands in only about 78%, because the fixed 87.5%
    throttle then fires too late. They reach the target in 200 of 200.

    Continuous tasks: the command itself, its main value moved up by
    `-main_threshold`, so the engine lights where the discrete pilot's does (the
    env's side-engine dead band, 0.5, plays `steer_deadband`'s part). The heuristic's
    own command (main_threshold=0) lands on the pad in only 155 of 200 (it fires too
    late, as above); the default lands in 200 of 200 and reaches the target in 200
    of 200 (seeds 100-299; `tests/test_task_pilots.py` checks a smaller sample).
    It is deterministic.
    """

    tasks = EVERY_TASK
    settings = {"main_threshold": number_in(), "steer_deadband": number_in(0.0)}

    def __init__(self, main_threshold: float = -0.5, steer_deadband: float = 0.5):
        super().__init__()
        self.main_threshold = main_threshold
        self.steer_deadband = steer_deadband

    @classmethod
    def act_batch(cls, pilots, observations):
        """Row by row on Python floats: up to a few dozen rows, faster than numpy on whole columns."""
        return as_actions(pilots, [p._act(row) for p, row in zip(pilots, np.asarray(observations).tolist())])

    def _act(self, state: list[float]):
        """The action for the observation values, as floats."""
        main_cmd, lateral_cmd = self.command(state)
        if self.task.continuous:
            return min(max(main_cmd - self.main_threshold, -1.0), 1.0), lateral_cmd
        main = 1 if main_cmd > self.main_threshold else 0
        steer = 1 if lateral_cmd < -self.steer_deadband else 2 if lateral_cmd > self.steer_deadband else 0
        return 3 * main + steer

    def command(self, state: list[float]) -> tuple[float, float]:
        """The [main, lateral] the task's aim gives for its observation (`Task.aim`: at the pad, at the target, ...)."""
        return self.task.aim(state)
