"""The `noop` pilot of Reddy et al.: never gives any input."""

from blendbench.actions import NO_INPUT
from blendbench.pilots.base import Pilot, register_pilot


@register_pilot("noop")
class NoopPilot(Pilot):
    """Always action 0 (no input). With it, `hoai` is the copilot alone."""

    def act(self, observation):
        return NO_INPUT
