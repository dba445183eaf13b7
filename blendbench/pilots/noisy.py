"""The `noisy` pilot: an optimal pilot whose actions are corrupted at random (Reddy et al.'s, or a uniform random action)."""

from blendbench.errors import BlendbenchError
from blendbench.pilots.base import EVERY_TASK, Pilot, as_actions, random_action, register_pilot
from blendbench.settings import UNIT, one_of

NOISES = ("reddy", "uniform")


@register_pilot("noisy")
class NoisyPilot(Pilot):
    """The base pilot's action, corrupted by `noise`.

    `reddy` (the discrete tasks only), as in Reddy's public notebook: two independent
    corruptions. With probability `noise_prob` the main engine is flipped
    ((a + 3) mod 6); with probability `noise_prob`, independently, the steering
    switches to one of the other two options, uniformly. Default 0.15 each (any
    corruption: 1 - 0.85^2 ≈ 0.28).

    `uniform`, as in Yoneda et al.'s diffusion copilot: with probability
    `noise_prob` the action is a uniform random one of the task's space (one of the
    6, or a command uniform in [-1, 1]^2). Their settings, 0.3 on the continuous
    lander and 0.6 on the reacher, are those tasks' `pilot=noisy` defaults
    (`conf/env/<task>.yaml`'s `pilot_settings`).
    """

    tasks = EVERY_TASK
    settings = {"noise_prob": UNIT, "noise": one_of(*NOISES)}

    def __init__(self, base: Pilot, noise_prob: float = 0.15, noise: str = "reddy"):
        super().__init__()
        self.base, self.noise = base, self.setting("noise", noise)
        self.noise_prob = self.setting("noise_prob", noise_prob)

    def check_task(self):
        if self.noise == "reddy" and self.task.continuous:
            raise BlendbenchError(f"noisy noise=reddy corrupts the 6 discrete actions: on env={self.task.name} use pilot.noise=uniform")

    def reset(self, seed=None):
        super().reset(seed)
        self.base.start_episode(self.rng.integers(2**63))

    @classmethod
    def act_batch(cls, pilots, observations):
        actions = type(pilots[0].base).act_batch([p.base for p in pilots], observations).tolist()
        return as_actions(pilots, [p._corrupt(a) for p, a in zip(pilots, actions)])

    def _corrupt(self, action):
        if self.noise == "uniform":
            return random_action(self.rng, self.task) if self.rng.random() < self.noise_prob else action
        if self.rng.random() < self.noise_prob:
            action = (action + 3) % 6
        if self.rng.random() < self.noise_prob:
            main, steer = divmod(action, 3)
            action = 3 * main + (steer + int(self.rng.integers(1, 3))) % 3
        return action
