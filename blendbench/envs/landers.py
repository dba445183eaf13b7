"""The lander of each task, by name (`tasks.py`)."""

from __future__ import annotations

from blendbench.envs.lunar_lander import BlendLunarLander
from blendbench.envs.lunar_reacher import BlendLunarReacher
from blendbench.tasks import PAD, Task, get_task

LANDER_KEYS = ("flat", "throttle", "max_steps", "scoring")  # a lander's settings in an env config (conf/env/*.yaml)


def make_lander(task: str | Task, render_mode: str | None = None, **settings) -> BlendLunarLander:
    """The task's lander with `settings` (any of `LANDER_KEYS`)."""
    task = get_task(task)
    cls = BlendLunarLander if task.goal == PAD else BlendLunarReacher
    return cls(render_mode=render_mode, continuous=task.continuous, **settings)
