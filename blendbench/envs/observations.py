"""What the copilot may see. It never sees the goal (the pad's x).

| view | size | content | source |
|---|---|---|---|
| `paper` | 7 | the state without the lander's x (and without the pad) | Singh & Heard 2023 |
| `reddy` | 15 | the 9 values with the pad's x set to 0, then a one-hot of the pilot's action | Reddy et al. 2018 |

`paper` is the same 7 values in every task (the goal's values come after them);
`reddy` is the discrete lander's alone.
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from blendbench.actions import N_ACTIONS
from blendbench.errors import BlendbenchError
from blendbench.tasks import LANDER, Task

VIEW_SIZES = {"paper": 7, "reddy": 9 + N_ACTIONS}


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


def copilot_view_space(view: str, pilot_space: spaces.Box) -> spaces.Box:
    """The observation space of `view`, given the pilot's."""
    if view == "paper":
        return spaces.Box(pilot_space.low[1:8], pilot_space.high[1:8], dtype=np.float32)
    low = np.concatenate([pilot_space.low[:8], [0.0], np.zeros(N_ACTIONS)]).astype(np.float32)
    high = np.concatenate([pilot_space.high[:8], [0.0], np.ones(N_ACTIONS)]).astype(np.float32)
    return spaces.Box(low, high, dtype=np.float32)
