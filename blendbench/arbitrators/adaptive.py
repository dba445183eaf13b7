"""Adaptive Aβ: β moved online by the team's performance and the pilot's workload (the paper's future work).

The paper ends (Sec. VI) with adapting β to the person's "past performance" and
"current state (e.g., workload, stress, fatigue)". This rule does both, every
step, within one episode (β starts again at `beta0` each episode, so an
episode's numbers do not depend on the ones before):

- performance: P_t, the sum of the team's rewards over the last `window` steps
  (50 = one second at 50 frames/s; the lander's reward is the change in its
  shaping minus fuel, so P_t is the team's recent progress). Then
  b_{t+1} = clip(b_t - rate * tanh(P_t / progress_scale), beta_min, beta_max):
  the copilot gets more say while the team loses ground and less while it gains.
- workload: W_t in [0, 1]. `workload: input_rate` is the pilot's own input rate,
  the share of the last `window` steps in which it proposed anything but "no
  input" (the paper's workload went with its Δ actions / min; on continuous
  commands, any that fires an engine). Any other name
  reads that live signal (an LSL stream's channel bound to the core, e.g. a chest
  strap's heart rate), mapped linearly from `workload_range` onto [0, 1].
  The executed β_t = clip(b_t + workload_gain * (W_t - 0.5), beta_min, beta_max):
  a busier pilot gets more help, as the paper's future work proposes.

Then, as Aβ, one coin a step: the copilot's action with probability β_t. The
defaults are one setting for every pilot, chosen before any pilot was run.
"""

from __future__ import annotations

from collections import deque

import numpy as np

from blendbench.actions import ACTION_SPACES, NO_INPUT, engine_pattern
from blendbench.arbitrators.base import COPILOT, PILOT, Arbitrator, select
from blendbench.arbitrators.registry import register_arbitrator
from blendbench.errors import BlendbenchError
from blendbench.settings import PAIR, TEXT, UNIT, number_in, whole_in

INPUT_RATE = "input_rate"


def performance_step(b: float, progress: float, rate: float, scale: float, low: float, high: float) -> float:
    """b after one step of recent progress `progress`: down when it is positive, up when negative, within [low, high]."""
    return min(max(b - rate * float(np.tanh(progress / scale)), low), high)


def workload_share(value: float | None, low: float, high: float) -> float:
    """A live signal's value as a workload in [0, 1] (0.5, neutral, before the first sample)."""
    if value is None or not np.isfinite(value):
        return 0.5
    return min(max((float(value) - low) / (high - low), 0.0), 1.0)


@register_arbitrator("adaptive")
class AdaptiveBlending(Arbitrator):
    """Aβ with β from the team's recent progress and the pilot's workload (module docstring: the rule)."""

    action_spaces = ACTION_SPACES
    settings = {"beta0": UNIT, "rate": number_in(0.0), "window": whole_in(1), "progress_scale": number_in(0.0, open_low=True), "workload": TEXT,
                "workload_gain": number_in(), "workload_range": PAIR, "beta_min": UNIT, "beta_max": UNIT}

    def __init__(self, beta0: float = 0.5, rate: float = 0.005, window: int = 50, progress_scale: float = 10.0,
                 workload: str = INPUT_RATE, workload_gain: float = 0.3, workload_range: tuple[float, float] = (0.0, 1.0),
                 beta_min: float = 0.1, beta_max: float = 0.9):
        super().__init__()
        self.beta0, self.beta_min, self.beta_max = (self.setting(k, v) for k, v in (("beta0", beta0), ("beta_min", beta_min), ("beta_max", beta_max)))
        if not self.beta_min <= self.beta0 <= self.beta_max:
            raise BlendbenchError(f"beta_min={beta_min} <= beta0={beta0} <= beta_max={beta_max} does not hold: adaptive needs it")
        self.rate, self.workload_gain = self.setting("rate", rate), self.setting("workload_gain", workload_gain)
        self.window, self.progress_scale = self.setting("window", window), self.setting("progress_scale", progress_scale)
        self.workload, self.workload_range = self.setting("workload", workload), tuple(self.setting("workload_range", workload_range))
        self.reset()

    def reset(self, seed=None):
        super().reset(seed)
        self.b = self.beta0  # the performance term
        self.rewards: deque[float] = deque(maxlen=self.window)
        self.inputs: deque[bool] = deque(maxlen=self.window)
        self.signal_value: float | None = None
        self.beta = self.beta0

    def signal_names(self):
        return () if self.workload == INPUT_RATE else (self.workload,)

    def workload_estimate(self) -> float:
        """W_t in [0, 1]: the pilot's recent input rate, or the bound signal's latest value on its range."""
        if self.workload == INPUT_RATE:
            return sum(self.inputs) / len(self.inputs) if self.inputs else 0.5
        return workload_share(self.signal_value, *self.workload_range)

    def observe(self, gave_input: bool, reward: float, signals: dict[str, float | None]) -> None:
        """One step's evidence: update the performance term, the workload, and the β of the next step."""
        self.rewards.append(float(reward))
        self.inputs.append(bool(gave_input))
        if self.workload != INPUT_RATE:
            self.signal_value = signals.get(self.workload)
        self.b = performance_step(self.b, sum(self.rewards), self.rate, self.progress_scale, self.beta_min, self.beta_max)
        beta = self.b + self.workload_gain * (self.workload_estimate() - 0.5)
        self.beta = min(max(beta, self.beta_min), self.beta_max)

    @classmethod
    def observe_batch(cls, arbitrators, pilot_actions, rewards, infos, signals):
        gave_input = (engine_pattern(pilot_actions) != NO_INPUT).tolist()  # a command counts when it fires an engine
        for arbitrator, given, reward in zip(arbitrators, gave_input, rewards):
            arbitrator.observe(given, reward, signals)

    @classmethod
    def decide_batch(cls, arbitrators, pilot_actions, copilot_actions, q_values=None):
        coins = [a.rng.random() < a.beta for a in arbitrators]  # each episode's own coin stream, as Aβ
        return select(coins, copilot_actions, pilot_actions), [COPILOT if c else PILOT for c in coins]

    def params(self):
        return {"beta0": self.beta0, "rate": self.rate, "window": self.window, "progress_scale": self.progress_scale,
                "workload": self.workload, "workload_gain": self.workload_gain, "beta_min": self.beta_min, "beta_max": self.beta_max}
