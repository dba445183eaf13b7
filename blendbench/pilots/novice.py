"""The `novice` pilot: a small model of the paper's participants, who crashed in 91% of their solo episodes.

Four things a first-time player gets wrong, each one parameter:

- `reaction_delay`: it acts on what it saw `reaction_delay` steps ago (50 steps
  a second), on top of the lag that held keys already add;
- `persistence`: with this probability it keeps holding the key it held (people
  press and release keys far less often than a controller switches: the paper's
  solo players changed action ~119 times a minute, the heuristic pilot ~1500);
  at 0.89 a key is held ~9 steps (0.18 s) on average, about a reaction time;
- `motor_noise`: with this probability it presses a uniformly random key;
- `main_threshold`: when it judges the main engine needed; the heuristic's
  command must exceed it (the optimal pilot's is -0.5). -0.95 fires it at
  almost any sign of falling, and with held keys it stays on too long: the
  newcomer's over-braking, climbing and tumbling that the paper's short (4 s)
  crashing episodes suggest.

Otherwise it flies as the optimal pilot (it sees the pad and aims for it). The
shipped parameters (conf/pilot/novice.yaml) are fitted to the paper's BL1 by
`blendbench-calibrate pilot=novice target=paper_bl1`: delay 1, persistence 0.89,
no random presses, main threshold -0.95. Flown alone on held-out seeds
(`blendbench +arbitrator=bl pilot=novice episodes=300 seed=0`) it crashes in
0.95 of episodes, succeeds in 0.05 and lands on the pad in 0.04 (BL1: 0.91,
0.02, 0.02), but its reward, -128, is not as low as BL1's -184: in this model
crashing more often is the only way to lose more reward, and the crash rate
was fitted first (calibration.py).
"""

from collections import deque

import numpy as np

from blendbench.actions import N_ACTIONS
from blendbench.pilots.base import Pilot, register_pilot
from blendbench.pilots.optimal import OptimalPilot
from blendbench.settings import UNIT, number_in, whole_in


@register_pilot("novice")
class NovicePilot(Pilot):
    """The optimal pilot, seen through a reaction delay, held keys, random presses and a misjudged main engine."""

    settings = {"reaction_delay": whole_in(0, 100), "persistence": UNIT, "motor_noise": UNIT, "main_threshold": number_in()}

    def __init__(self, reaction_delay: int = 12, persistence: float = 0.9, motor_noise: float = 0.05, main_threshold: float = 0.0):
        super().__init__()
        self.reaction_delay = self.setting("reaction_delay", reaction_delay)  # steps
        self.persistence = self.setting("persistence", persistence)
        self.motor_noise = self.setting("motor_noise", motor_noise)
        self.main_threshold = self.setting("main_threshold", main_threshold)
        self.base = OptimalPilot(main_threshold=self.main_threshold)
        self.seen: deque = deque(maxlen=reaction_delay + 1)
        self._last: int | None = None

    def reset(self, seed=None):
        super().reset(seed)
        self.seen.clear()
        self._last = None

    @classmethod
    def act_batch(cls, pilots, observations):
        for pilot, row in zip(pilots, np.array(observations)):  # a copy: the core overwrites its states in place
            pilot.seen.append(row)
        seen = np.array([p.seen[0] for p in pilots])  # the oldest kept: `reaction_delay` steps ago (the first state early on)
        intended = OptimalPilot.act_batch([p.base for p in pilots], seen)
        return np.array([p._press(int(a)) for p, a in zip(pilots, intended.tolist())], dtype=np.int64)

    def _press(self, intended: int) -> int:
        """Two coins a step (hold, slip) and a key draw on a slip: the same draws whatever happens."""
        hold, slip, key = self.rng.random() < self.persistence, self.rng.random() < self.motor_noise, int(self.rng.integers(N_ACTIONS))
        action = self._last if hold and self._last is not None else intended
        if slip:
            action = key
        self._last = action
        return action

    def params(self) -> dict:
        return {"reaction_delay": self.reaction_delay, "persistence": self.persistence,
                "motor_noise": self.motor_noise, "main_threshold": self.main_threshold}
