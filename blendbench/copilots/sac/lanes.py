"""What a continuous copilot trains on: `num_envs` landers of one task stepped in lockstep, as one batched torchrl env.

| task (`blendbench/tasks.py`) | env | the copilot trains on |
|---|---|---|
| `lunarlander_continuous` | `BlendLunarLander(continuous=True)` | its flat training variant (`flat=True`): flat ground, distance term -100|y| |
| `lunarreacher_continuous` | `BlendLunarReacher(continuous=True)` | the reacher itself: a hidden random target each episode |

The copilot is goal-blind: it sees the `paper` view, the state's values 1..7
(y, vx, vy, angle, spin, the two leg contacts: no lander x, no pad, no target).
An expert (`view="full"`: IDA's, `experts/ida.py`) sees the whole state, the goal included.
`ContinuousLanes` is a torchrl `EnvBase` of batch size `num_envs` over a
`SharedControlCore` whose lanes' arbitrator is `ai` (the copilot flies alone),
so training steps the same shared-control step as evaluation; torchrl's
`Collector` runs it (`sac.py`). The landers are stepped here, in one batched
call, not in subprocesses: a Box2D step (~35 µs) is far cheaper than passing
data between processes. Its keys:

| key | shape | what |
|---|---|---|
| `observation` | (N, 7) float32 | the paper view (the full view: (N, 9) on the lander, (N, 10) on the reacher) |
| `action` | (N, 2) float32 | in [-1, 1]: main engine, side engines (gymnasium's continuous semantics) |
| `episode_return` | (N, 1) float64 | the episode's return so far: at a done step, the finished episode's |
| `outcome` | (N,) int64 | at a done step its outcome (`OUTCOMES`: 1 crash, 2 success, 3 timeout), else 0 |
| `on_pad` | (N,) bool | at a done step, whether the lander came to rest between the flags (the lander's real task) |
| `reward`, `done`, `terminated` | (N, 1) | as torchrl has them; `done` is terminated or timed out |

The first reset seeds lane i with `seed + i`; later resets (torchrl's
auto-reset of a done lane) continue that lane's own RNG.
"""

from __future__ import annotations

import numpy as np
import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.data import Bounded, Categorical, Composite, Unbounded
from torchrl.envs import EnvBase

from blendbench.arbitrators import make_arbitrator
from blendbench.envs.core import SharedControlCore
from blendbench.errors import BlendbenchError
from blendbench.tasks import PAD
from blendbench.tasks import TASKS as ALL_TASKS

TASKS = tuple(name for name, task in ALL_TASKS.items() if task.continuous)  # blendbench/tasks.py's continuous ones
OUTCOMES = ("none", "crash", "success", "timeout")  # the `outcome` key's codes
OUTCOME_CODE = {name: code for code, name in enumerate(OUTCOMES)}
VIEW = slice(1, 8)  # the paper view: the state without the lander's x, and without the goal (pad or target)
OBSERVATION_SIZE = 7
VIEWS = {"paper": VIEW, "full": slice(None)}  # full: the pilot's observation, the goal included (an expert's)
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
    return OBSERVATION_SIZE if check_view(view) == "paper" else ALL_TASKS[check_task(task)].obs_size


def make_core(task: str, lanes: int, flat: bool, max_steps: int = 1000) -> SharedControlCore:
    """`lanes` landers of continuous `task`, each flown by the copilot alone (`ai`); `flat` (the training variant) is the pad lander's only."""
    if flat and ALL_TASKS[check_task(task)].goal != PAD:
        raise BlendbenchError(f"flat=true is not allowed for {task}: the flat training variant is the pad lander's")
    return SharedControlCore([make_arbitrator("ai") for _ in range(lanes)], task=task, flat=flat, max_steps=max_steps)


class ContinuousLanes(EnvBase):
    """`num_envs` continuous landers of `task`, seen through `view` (`VIEWS`)."""

    def __init__(self, task: str, num_envs: int, seed: int, flat: bool, max_steps: int = 1000, view: str = "paper"):
        super().__init__(batch_size=torch.Size([num_envs]))
        n = num_envs
        self.task, self.seed = check_task(task), seed
        self.view = VIEWS[check_view(view)]
        self.core = make_core(task, n, flat, max_steps)
        self.no_input = np.zeros((n, ACTION_SIZE))  # the pilot's proposals: none (the `ai` arbitrator executes the copilot's)
        self.started = False
        self.returns = np.zeros(n)
        self.observation_spec = Composite(
            observation=Unbounded(shape=(n, view_size(task, view))),
            episode_return=Unbounded(shape=(n, 1), dtype=torch.float64),
            outcome=Categorical(len(OUTCOMES), shape=(n,)),
            on_pad=Categorical(2, shape=(n,), dtype=torch.bool),
            shape=(n,),
        )
        self.action_spec = Bounded(-1.0, 1.0, shape=(n, ACTION_SIZE))
        self.reward_spec = Unbounded(shape=(n, 1))

    @property
    def states(self) -> np.ndarray:
        """(N, d): the landers' full states (the pilot's observation, goal included)."""
        return self.core.states

    def _reset(self, tensordict: TensorDictBase | None, **kwargs) -> TensorDict:
        """Reset the lanes flagged by `_reset` (all without it: seeded the first time); the others report their current state."""
        everyone = np.arange(self.core.lanes)
        if not self.started:
            self.started, lanes = True, everyone
            seeds = [self.seed + int(i) for i in lanes]
        else:
            flagged = tensordict is not None and "_reset" in tensordict.keys()
            lanes = np.flatnonzero(tensordict["_reset"].reshape(-1).numpy()) if flagged else everyone
            seeds = [None] * len(lanes)
        for i, seed in zip(lanes.tolist(), seeds):
            self.core.reset(i, seed)
        self.returns[lanes] = 0.0
        not_done = torch.zeros(self.core.lanes, 1, dtype=torch.bool)
        nothing = np.zeros(self.core.lanes, dtype=np.int64)
        return self._output(not_done, not_done, nothing, nothing.astype(bool))

    def _step(self, tensordict: TensorDictBase) -> TensorDict:
        out = self.core.step(self.no_input, tensordict["action"].numpy())
        rewards, terminated = np.array(out.rewards), np.array(out.terminated)
        done = terminated | np.array(out.truncated)
        outcomes = np.array([OUTCOME_CODE[info["outcome"]] if "outcome" in info else 0 for info in out.infos], dtype=np.int64)
        on_pad = np.array([info.get("on_pad", False) for info in out.infos], dtype=bool)
        self.returns += rewards
        result = self._output(torch.from_numpy(done).unsqueeze(-1), torch.from_numpy(terminated).unsqueeze(-1), outcomes, on_pad)
        result["reward"] = torch.from_numpy(rewards).float().unsqueeze(-1)
        return result

    def _set_seed(self, seed: int | None) -> None:
        """The lanes are seeded at construction (`seed`); torchrl's seed is not used."""

    def _output(self, done: torch.Tensor, terminated: torch.Tensor, outcomes: np.ndarray, on_pad: np.ndarray) -> TensorDict:
        return TensorDict(
            {
                "observation": torch.from_numpy(np.array(self.core.states[:, self.view], dtype=np.float32)),  # a copy: the states change in place
                "episode_return": torch.from_numpy(self.returns.copy()).unsqueeze(-1),
                "outcome": torch.from_numpy(outcomes),
                "on_pad": torch.from_numpy(on_pad),
                "done": done,
                "terminated": terminated,
            },
            batch_size=self.batch_size,
        )
