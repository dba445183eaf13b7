"""What a continuous copilot trains on: `num_envs` landers of one task stepped in lockstep, as one batched torchrl env.

| task (`blendbench/tasks.py`) | env | the copilot trains on |
|---|---|---|
| `lunarlander_continuous` | `BlendLunarLander(continuous=True)` | its flat training variant (`flat=True`): flat ground, distance term -100|y| |
| `lunarreacher_continuous` | `BlendLunarReacher(continuous=True)` | the reacher itself: a hidden random target each episode |

The copilot is goal-blind: it sees the `paper` view (`envs/observations.py`).
An expert (`view="full"`: IDA's, `experts/ida.py`) sees the whole state, the goal included.
`ContinuousLanes` is `common/lanes.py`'s `Lanes` (a torchrl `EnvBase` over a
`SharedControlCore`, run by torchrl's `Collector`, `sac/train.py`) whose lanes'
arbitrator is `ai` (the copilot flies alone), so training steps the same
shared-control step as evaluation. Its keys, beside the common ones:

| key | shape | what |
|---|---|---|
| `action` | (N, 2) float32 | in [-1, 1]: main engine, side engines (gymnasium's continuous semantics) |
| `outcome` | (N,) int64 | at a done step its outcome (`OUTCOMES`: 1 crash, 2 success, 3 timeout), else 0 |
| `on_pad` | (N,) bool | at a done step, whether the lander came to rest between the flags (the lander's real task) |
"""

from __future__ import annotations

import numpy as np
import torch
from tensordict import TensorDictBase
from torchrl.data import Bounded, Categorical

from blendbench.arbitrators import make_arbitrator
from blendbench.copilots.common.lanes import Lanes
from blendbench.envs.core import CoreStep, SharedControlCore
from blendbench.envs.observations import FULL, observation_size
from blendbench.errors import BlendbenchError
from blendbench.tasks import TASKS as ALL_TASKS
from blendbench.tasks import get_task

TASKS = tuple(name for name, task in ALL_TASKS.items() if task.continuous)  # blendbench/tasks.py's continuous ones
OUTCOMES = ("none", "crash", "success", "timeout")  # the `outcome` key's codes
OUTCOME_CODE = {name: code for code, name in enumerate(OUTCOMES)}
VIEWS = ("paper", FULL)  # paper: goal-blind (envs/observations.py); full: the pilot's observation, the goal included (an expert's)
OBSERVATION_SIZE = observation_size("paper")
ACTION_SIZE = 2


def check_task(task: str) -> str:
    if task not in TASKS:
        raise BlendbenchError(f"task={task!r} is not allowed: a continuous copilot trains on a task with continuous actions, one of {', '.join(TASKS)}")
    return task


def check_view(view: str) -> str:
    if view not in VIEWS:
        raise BlendbenchError(f"observation={view!r} is not allowed: a SAC agent sees one of {', '.join(VIEWS)}")
    return view


def view_size(task: str, view: str) -> int:
    """The observation's width: 7 for the paper view, the task's own (9 or 10, `tasks.py`) for the full one."""
    return observation_size(check_view(view), check_task(task))


def make_core(task: str, lanes: int, flat: bool, max_steps: int = 1000) -> SharedControlCore:
    """`lanes` landers of continuous `task`, each flown by the copilot alone (`ai`); `flat` where the task has the training variant."""
    if flat and not get_task(check_task(task)).has_flat_variant:
        raise BlendbenchError(f"flat=true is not allowed for {task}: the flat training variant is the pad lander's")
    return SharedControlCore([make_arbitrator("ai") for _ in range(lanes)], task=task, flat=flat, max_steps=max_steps)


class ContinuousLanes(Lanes):
    """`num_envs` continuous landers of `task`, seen through `view` (`VIEWS`)."""

    def __init__(self, task: str, num_envs: int, seed: int, flat: bool, max_steps: int = 1000, view: str = "paper"):
        n, task, view = num_envs, check_task(task), check_view(view)
        specs = {"outcome": Categorical(len(OUTCOMES), shape=(n,)), "on_pad": Categorical(2, shape=(n,), dtype=torch.bool)}
        super().__init__(make_core(task, n, flat, max_steps), view, seed, specs, Bounded(-1.0, 1.0, shape=(n, ACTION_SIZE)))
        self.task = task
        self.no_input = np.zeros((n, ACTION_SIZE))  # the pilot's proposals: none (the `ai` arbitrator executes the copilot's)

    def _reset_keys(self, lanes: np.ndarray) -> dict[str, torch.Tensor]:
        nothing = np.zeros(self.core.lanes, dtype=np.int64)
        return self._keys(nothing, nothing.astype(bool))

    def _core_arguments(self, tensordict: TensorDictBase) -> tuple:
        return self.no_input, tensordict["action"].numpy()

    def _step_keys(self, out: CoreStep) -> dict[str, torch.Tensor]:
        outcomes = np.array([OUTCOME_CODE[info["outcome"]] if "outcome" in info else 0 for info in out.infos], dtype=np.int64)
        on_pad = np.array([info.get("on_pad", False) for info in out.infos], dtype=bool)
        return self._keys(outcomes, on_pad)

    @staticmethod
    def _keys(outcomes: np.ndarray, on_pad: np.ndarray) -> dict[str, torch.Tensor]:
        return {"outcome": torch.from_numpy(outcomes), "on_pad": torch.from_numpy(on_pad)}
