"""What the copilot may see. It never sees the goal (the pad's x).

| view | size | content | source |
|---|---|---|---|
| `paper` | 7 | the state without the lander's x (and without the pad) | Singh & Heard 2023 |
| `reddy` | 15 | the 9 values with the pad's x set to 0, then a one-hot of the pilot's action | Reddy et al. 2018 |
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from blendbench.envs.lunar_lander import N_ACTIONS
from blendbench.errors import BlendbenchError

VIEW_SIZES = {"paper": 7, "reddy": 9 + N_ACTIONS}


def check_view(view: str) -> str:
    if view not in VIEW_SIZES:
        raise BlendbenchError(f"unknown copilot observation '{view}': allowed are {', '.join(VIEW_SIZES)}")
    return view


def copilot_view(view: str, observation: np.ndarray, pilot_action: int) -> np.ndarray:
    """The copilot's observation, made from the pilot's 9-value one and the pilot's action."""
    if view == "paper":
        return observation[1:8]
    out = np.zeros(VIEW_SIZES["reddy"], dtype=np.float32)
    out[:8] = observation[:8]
    out[9 + int(pilot_action)] = 1.0
    return out


def copilot_view_batch(view: str, observations: np.ndarray, pilot_actions: np.ndarray) -> np.ndarray:
    """`copilot_view` for a batch: observations (N, 9) and pilot actions (N,) give (N, view size)."""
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
