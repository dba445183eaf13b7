"""The `laggy` pilot of Reddy et al.: an optimal pilot that often repeats its last action."""

from blendbench.pilots.base import EVERY_TASK, Pilot, as_actions, register_pilot
from blendbench.settings import UNIT


@register_pilot("laggy")
class LaggyPilot(Pilot):
    """With probability `lag_prob` repeat the previous action (or command), else ask the base pilot.

    Default 0.8, Reddy's public notebook (`LaggyPilotPolicy(lag_prob=0.8)`); later
    work (Du et al.'s AvE, Yoneda et al.'s diffusion copilot) uses 0.85, the
    continuous lander's and the reacher's `pilot=laggy` default (`conf/env/<task>.yaml`).
    The first step of an episode always asks the base pilot.
    """

    tasks = EVERY_TASK
    settings = {"lag_prob": UNIT}

    def __init__(self, base: Pilot, lag_prob: float = 0.8):
        super().__init__()
        self.base = base
        self.lag_prob = self.setting("lag_prob", lag_prob)
        self._last = None

    def reset(self, seed=None):
        super().reset(seed)
        self.base.start_episode(self.rng.integers(2**63))
        self._last = None

    @classmethod
    def act_batch(cls, pilots, observations):
        """A lag coin a lane; the base pilots of the lanes that do not lag are asked together."""
        asked = [i for i, p in enumerate(pilots) if p._last is None or p.uniform() >= p.lag_prob]
        if asked:
            bases = [pilots[i].base for i in asked]
            for i, action in zip(asked, type(bases[0]).act_batch(bases, observations[asked]).tolist()):
                pilots[i]._last = action
        return as_actions(pilots, [p._last for p in pilots])
