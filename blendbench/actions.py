"""The landers' two action spaces, below every subpackage that needs them (envs, arbitrators, pilots).

**Discrete** (the paper's): 6 actions, `a = 3*main + steer`: main in {0 off, 1 on},
steer in {0 none, 1 left, 2 right}. Action 0 is "no input", both engines off
(the paper's HoAI reads it as "the human suggests nothing").

**Continuous** (gymnasium's `LunarLanderContinuous`): a command `[main, lateral]`
in [-1, 1]^2. Main engine off for main <= 0, else at 50-100% power; side engines
off for |lateral| <= 0.5, else left (< 0) or right (> 0) at 50-100%. The command
(0, 0) is "no input" (a keyboard with no key held); `hoai` reads a command inside
its dead band as no input.
"""

from __future__ import annotations

import numpy as np

from blendbench.errors import BlendbenchError

DISCRETE, CONTINUOUS = "discrete", "continuous"
ACTION_SPACES = (DISCRETE, CONTINUOUS)
N_ACTIONS = 6
NO_INPUT = 0
COMMAND_SIZE = 2  # a continuous command: [main, lateral]
NO_COMMAND = (0.0, 0.0)


def split_action(action: int) -> tuple[int, int]:
    """(main, steer) of a 6-way action: main in {0, 1}, steer in {0 none, 1 left, 2 right}."""
    return divmod(int(action), 3)


def is_action(action) -> bool:
    """True for an integer 0..5 (a cheap stand-in for `Discrete(6).contains` on the hot path)."""
    return isinstance(action, (int, np.integer)) and not isinstance(action, bool) and 0 <= action < N_ACTIONS


def check_actions(who: str, actions, space: str = DISCRETE) -> np.ndarray:
    """`actions` checked for `space`: (N,) int64 of 0..5, or (N, 2) float64 commands in [-1, 1]; else a one-line error."""
    if space == CONTINUOUS:
        return check_commands(who, actions)
    array = np.asarray(actions)
    if array.dtype == np.int64 and (array.size == 0 or array.view(np.uint64).max() < N_ACTIONS):  # negatives wrap to huge
        return array
    if array.dtype.kind in "iu" and (array.size == 0 or (array.min() >= 0 and array.max() < N_ACTIONS)):
        return array.astype(np.int64)
    bad = next((a for a in np.ravel(array).tolist() if not is_action(a)), actions)
    raise BlendbenchError(f"{who} action {bad!r} is not allowed: actions are integers 0..{N_ACTIONS - 1}")


def check_commands(who: str, commands) -> np.ndarray:
    """`commands` as an (N, 2) float64 array of float32 values (the action space's) if each is a finite
    [main, lateral] in [-1, 1], else a one-line error."""
    try:
        array = np.asarray(commands, dtype=np.float64)
    except (TypeError, ValueError):
        raise BlendbenchError(f"{who} action {commands!r} is not allowed: continuous actions are [main, lateral] pairs in [-1, 1]") from None
    if array.ndim != 2 or array.shape[1] != COMMAND_SIZE:
        raise BlendbenchError(f"{who} actions of shape {array.shape} are not allowed: continuous actions are (N, 2), a [main, lateral] pair a lane")
    bad = ~(np.abs(array) <= 1.0).all(axis=1)  # NaN fails the comparison too
    if bad.any():
        raise BlendbenchError(f"{who} action {array[bad][0].tolist()} is not allowed: continuous actions are [main, lateral] pairs in [-1, 1]")
    return array.astype(np.float32).astype(np.float64)  # the Box's float32 values: what an episode records, replayed exactly


def check_space(space: str) -> str:
    if space not in ACTION_SPACES:
        raise BlendbenchError(f"unknown action space {space!r}: allowed are {', '.join(ACTION_SPACES)}")
    return space


def engine_pattern(actions: np.ndarray) -> np.ndarray:
    """The 6-way action whose engines each action fires: itself for 6-way actions, for (N, 2) commands
    3*(main > 0) + (1 left if lateral < -0.5, 2 right if lateral > 0.5, else 0). Metrics compare and count changes on it."""
    actions = np.asarray(actions)
    if actions.ndim == 1:
        return actions
    steer = np.where(actions[:, 1] < -0.5, 1, np.where(actions[:, 1] > 0.5, 2, 0))
    return 3 * (actions[:, 0] > 0.0) + steer
