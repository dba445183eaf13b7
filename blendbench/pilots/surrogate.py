"""IDA's `surrogate` pilot (McMahan et al. 2024): the optimal pilot corrupted through a two-state Markov switch."""

from blendbench.pilots.base import EVERY_TASK, Pilot, as_actions, random_action, register_pilot
from blendbench.settings import UNIT, one_of

CORRUPTIONS = ("noise", "lag")


@register_pilot("surrogate")
class SurrogatePilot(Pilot):
    """The base pilot's action, except while the corruption switch is on.

    Every step the switch moves first: off -> on with `corruption_prob`, on -> off
    with `restore_prob` (each episode starts off); at 0.1 / 0.1 (IDA's) about half
    the steps are corrupted at stationarity, in runs of 10 steps on average. While
    on, `noise` proposes a uniform random action of the task's space (one of the 6,
    or a command uniform in [-1, 1]^2) and `lag` repeats the pilot's previous
    proposal (the base pilot's on an episode's first step). The base pilot is
    asked every step, so its own stream does not depend on the switch.
    """

    tasks = EVERY_TASK
    settings = {"corruption": one_of(*CORRUPTIONS), "corruption_prob": UNIT, "restore_prob": UNIT}

    def __init__(self, base: Pilot, corruption: str = "noise", corruption_prob: float = 0.1, restore_prob: float = 0.1):
        super().__init__()
        self.base, self.corruption = base, self.setting("corruption", corruption)
        self.corruption_prob = self.setting("corruption_prob", corruption_prob)
        self.restore_prob = self.setting("restore_prob", restore_prob)
        self.corrupted, self._last = False, None

    def reset(self, seed=None):
        super().reset(seed)
        self.base.start_episode(self.rng.integers(2**63))
        self.corrupted, self._last = False, None

    @classmethod
    def act_batch(cls, pilots, observations):
        actions = type(pilots[0].base).act_batch([p.base for p in pilots], observations)
        return as_actions(pilots, [p._proposal(a) for p, a in zip(pilots, actions.tolist())])

    def _proposal(self, base_action):
        """Move the switch, then the action: one coin a step, and one random action while `noise` is on."""
        flip = self.restore_prob if self.corrupted else self.corruption_prob
        self.corrupted = self.corrupted != (self.rng.random() < flip)
        action = base_action
        if self.corrupted and self.corruption == "noise":
            action = random_action(self.rng, self.task)
        elif self.corrupted and self._last is not None:
            action = self._last
        self._last = action
        return action
