"""The tasks blendbench benchmarks: a lander, a hidden goal and an action space.

| task (`env=`) | goal | actions | pilot's observation | gymnasium id |
|---|---|---|---|---|
| `lunarlander` | a random pad | `Discrete(6)` | `Box(9)`: 8 values + the pad's x | `blendbench/LunarLander-v0` |
| `lunarlander_continuous` | a random pad | `Box(2)` in [-1, 1] | `Box(9)` | `blendbench/LunarLanderContinuous-v0` |
| `lunarreacher` | a target in the sky | `Discrete(6)` | `Box(10)`: 8 values + the target's x, y | `blendbench/LunarReacher-v0` |
| `lunarreacher_continuous` | a target in the sky | `Box(2)` | `Box(10)` | `blendbench/LunarReacherContinuous-v0` |

The first 8 observation values are gymnasium's in every task; the goal's
values follow them. The copilot never sees the goal (`envs/observations.py`).
Below every subpackage that needs it (envs, arbitrators, pilots), as `actions.py`.
"""

from __future__ import annotations

from dataclasses import dataclass

from blendbench.actions import CONTINUOUS, DISCRETE
from blendbench.errors import BlendbenchError

PAD, TARGET = "pad", "target"
METRICS = ("reward", "time_per_episode_s", "crash_rate", "success_rate", "pad_rate", "timeout_rate", "hover_rate",
           "delta_actions_per_min", "copilot_share", "agreement")  # every per-episode metric (evaluation/metrics.py)
PAD_ONLY_METRICS = ("pad_rate", "hover_rate")  # always 0 on a task without a pad


@dataclass(frozen=True)
class Task:
    name: str  # the env config's `name`: the leaderboard's env column and file stem
    goal: str  # pad or target
    action_space: str  # discrete or continuous
    lander_id: str  # the gymnasium id of the lander alone
    shared_id: str  # the PettingZoo id of the shared-control env

    @property
    def obs_size(self) -> int:
        """The pilot's observation: the 8 values, then the goal's (the pad's x, or the target's x and y)."""
        return 9 if self.goal == PAD else 10

    @property
    def continuous(self) -> bool:
        return self.action_space == CONTINUOUS

    @property
    def metrics(self) -> tuple[str, ...]:
        """The per-episode metrics that mean something on this task: the pad's (`pad_rate`, `hover_rate`) only where there is one."""
        return METRICS if self.goal == PAD else tuple(m for m in METRICS if m not in PAD_ONLY_METRICS)

    @property
    def goal_description(self) -> str:
        """The goal in words, for tables and reports."""
        return "the pad" if self.goal == PAD else "a target in the sky"


TASKS = {
    t.name: t
    for t in (
        Task("lunarlander", PAD, DISCRETE, "blendbench/LunarLander-v0", "blendbench/SharedLunarLander-v0"),
        Task("lunarlander_continuous", PAD, CONTINUOUS, "blendbench/LunarLanderContinuous-v0", "blendbench/SharedLunarLanderContinuous-v0"),
        Task("lunarreacher", TARGET, DISCRETE, "blendbench/LunarReacher-v0", "blendbench/SharedLunarReacher-v0"),
        Task("lunarreacher_continuous", TARGET, CONTINUOUS, "blendbench/LunarReacherContinuous-v0", "blendbench/SharedLunarReacherContinuous-v0"),
    )
}
LANDER = TASKS["lunarlander"]


def get_task(name: str | Task) -> Task:
    """The task `name` (a Task passes through), else a one-line error naming the tasks."""
    if isinstance(name, Task):
        return name
    if name not in TASKS:
        raise BlendbenchError(f"unknown task env.name={name!r}: allowed are {', '.join(TASKS)}")
    return TASKS[name]
