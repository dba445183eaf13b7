"""The `sensor` pilot of Reddy et al.: steers towards the pad, never fires the main engine."""

from blendbench.pilots.base import Pilot, register_pilot
from blendbench.settings import number_in

LEFT, RIGHT, NONE = 1, 2, 0


@register_pilot("sensor")
class SensorPilot(Pilot):
    """Steer left when the pad is more than `threshold` to the left, right when to the right, else no input.

    d = pad_x - lander_x (observation[8] - observation[0]); threshold 0.1 as in
    Reddy's public notebook. It only tells the copilot where the goal is.
    """

    settings = {"threshold": number_in(0.0)}  # in the observation's x units (the screen is [-1, 1])

    def __init__(self, threshold: float = 0.1):
        super().__init__()
        self.threshold = threshold

    def act(self, observation):
        d = float(observation[8] - observation[0])
        if d < -self.threshold:
            return LEFT
        if d > self.threshold:
            return RIGHT
        return NONE
