"""The `noop` pilot of Reddy et al.: never gives any input."""

from blendbench.pilots.base import EVERY_TASK, Pilot, no_input, register_pilot


@register_pilot("noop")
class NoopPilot(Pilot):
    """Always no input: action 0, or the command (0, 0). With it, `hoai` is the copilot alone."""

    tasks = EVERY_TASK

    def act(self, observation):
        return no_input(self.task)
