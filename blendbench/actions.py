"""The lander's 6 discrete actions, below every subpackage that needs them (envs, arbitrators, pilots).

`a = 3*main + steer`: main in {0 off, 1 on}, steer in {0 none, 1 left, 2 right}.
Action 0 is "no input", both engines off (the paper's HoAI reads it as "the human suggests nothing").
"""

from __future__ import annotations

import numpy as np

from blendbench.errors import BlendbenchError

N_ACTIONS = 6
NO_INPUT = 0


def split_action(action: int) -> tuple[int, int]:
    """(main, steer) of a 6-way action: main in {0, 1}, steer in {0 none, 1 left, 2 right}."""
    return divmod(int(action), 3)


def is_action(action) -> bool:
    """True for an integer 0..5 (a cheap stand-in for `Discrete(6).contains` on the hot path)."""
    return isinstance(action, (int, np.integer)) and not isinstance(action, bool) and 0 <= action < N_ACTIONS


def check_actions(who: str, actions) -> np.ndarray:
    """`actions` as an int64 array if every one is an integer 0..5, else a one-line error naming the first bad one."""
    array = np.asarray(actions)
    if array.dtype == np.int64 and (array.size == 0 or array.view(np.uint64).max() < N_ACTIONS):  # negatives wrap to huge
        return array
    if array.dtype.kind in "iu" and (array.size == 0 or (array.min() >= 0 and array.max() < N_ACTIONS)):
        return array.astype(np.int64)
    bad = next((a for a in np.ravel(array).tolist() if not is_action(a)), actions)
    raise BlendbenchError(f"{who} action {bad!r} is not allowed: actions are integers 0..{N_ACTIONS - 1}")
