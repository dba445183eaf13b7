"""What the copilot may see. It never sees the goal (the pad's x).

| view | size | content | source |
|---|---|---|---|
| `paper` | 7 | the state without the lander's x (and without the pad) | Singh & Heard 2023 |
| `reddy` | 15 | the 9 values with the pad's x set to 0, then a one-hot of the pilot's action | Reddy et al. 2018 |

`paper` is the same 7 values in every task (the goal's values come after them);
`reddy` is the discrete lander's alone. A trained agent may also see `full`, the
pilot's own observation, the goal included (the trained pilot, IDA's experts):
`observation_size` and `agent_views` give every view, this one too.
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from blendbench.actions import N_ACTIONS
from blendbench.errors import BlendbenchError
from blendbench.tasks import LANDER, Task, get_task

VIEW_SIZES = {"paper": 7, "reddy": 9 + N_ACTIONS}
FULL = "full"  # an agent that sees all the task's values (9, or 10 on the reacher): never a copilot's view


def check_view(view: str) -> str:
    if view not in VIEW_SIZES:
        raise BlendbenchError(f"unknown copilot observation '{view}': allowed are {', '.join(VIEW_SIZES)}")
    return view


def check_view_for(view: str, task: Task) -> str:
    """`view` if the copilot of `task` can have it, else a one-line error."""
    if view == "reddy" and task != LANDER:
        raise BlendbenchError(f"copilot observation 'reddy' is the discrete lunarlander's alone, not {task.name}'s: use paper")
    return view


def copilot_views(view: str, observations: np.ndarray, pilot_actions: np.ndarray) -> np.ndarray:
    """The copilots' observations, (N, view size), from the pilots' (N, obs size) and the pilots' actions (N,)."""
    if view == "paper":
        return observations[:, 1:8]
    out = np.zeros((len(observations), VIEW_SIZES["reddy"]), dtype=np.float32)
    out[:, :8] = observations[:, :8]
    out[np.arange(len(observations)), 9 + np.asarray(pilot_actions, dtype=np.int64)] = 1.0
    return out


def observation_size(view: str, task: str | Task = LANDER) -> int:
    """How many values an agent of `view` (a copilot's, or `full`) observes on `task`."""
    return get_task(task).obs_size if view == FULL else VIEW_SIZES[check_view(view)]


def agent_views(view: str, observations: np.ndarray, pilot_actions: np.ndarray | None = None) -> np.ndarray:
    """What an agent of `view` sees of the pilots' `observations`, as a new float32 array (never a view of them)."""
    seen = observations if view == FULL else copilot_views(view, observations, pilot_actions)
    return np.array(seen, dtype=np.float32)


def copilot_view_space(view: str, pilot_space: spaces.Box) -> spaces.Box:
    """The observation space of `view`, given the pilot's."""
    if view == "paper":
        return spaces.Box(pilot_space.low[1:8], pilot_space.high[1:8], dtype=np.float32)
    low = np.concatenate([pilot_space.low[:8], [0.0], np.zeros(N_ACTIONS)]).astype(np.float32)
    high = np.concatenate([pilot_space.high[:8], [0.0], np.ones(N_ACTIONS)]).astype(np.float32)
    return spaces.Box(low, high, dtype=np.float32)
