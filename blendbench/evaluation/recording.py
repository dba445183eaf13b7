"""The batched evaluation's recording: every lane's steps written into shared arrays, one numpy call a field a step.

`LaneRecorder` holds, for each lane, the current episode's states, actions,
sources, rewards and Q-values in preallocated (lanes, steps, ...) arrays; a step
of k lanes is one fancy-indexed assignment a field (into the arrays' flat
views: one index array, cheaper than a pair), not k Python appends, and the rows
are not Python containers for the garbage collector to walk. When a lane's
episode ends, `finish` copies its rows out into an `Episode`
(`episode.episode_of`, as the one-at-a-time `EpisodeRecorder` does), the same
values: numpy's rounding to int8 and float32 is the same whether it happens row
by row or at the end.
"""

from __future__ import annotations

import numpy as np

from blendbench.evaluation.episode import SOURCE_INDEX, Episode, episode_of


class LaneRecorder:
    """The current episode of each of `lanes` lanes of a task with observations of `obs_size` values."""

    def __init__(self, lanes: int, obs_size: int, continuous: bool, capacity: int = 1024):
        """`capacity`: the steps an episode may have before the arrays grow."""
        action = ((2,), np.float64) if continuous else ((), np.int64)
        shapes = {"a_h": action, "a_r": action, "a_x": action, "src": ((), np.int8), "rew": ((), np.float64)}
        self.arrays = {name: np.zeros((lanes, capacity) + shape, dtype) for name, (shape, dtype) in shapes.items()}
        self.arrays["states"] = np.zeros((lanes, capacity + 1, obs_size), np.float32)  # one more: the reset's
        self.seeds = [0] * lanes
        self.t = np.zeros(lanes, dtype=np.int64)  # steps recorded in each lane's episode
        self._views()

    def _views(self) -> None:
        """Each array's flat view, (lanes * its steps, ...): row `lane * steps + t` is lane `lane`'s step t."""
        self.capacity = self.arrays["rew"].shape[1]
        self.flat = {name: a.reshape((-1,) + a.shape[2:]) for name, a in self.arrays.items()}

    def start(self, lane: int, seed: int, first_state: np.ndarray) -> None:
        self.seeds[lane] = seed
        self.t[lane] = 0
        self.arrays["states"][lane, 0] = first_state

    def record(self, lanes, a_h, a_r, a_x, sources: list[str], rewards: list[float], q, states: np.ndarray) -> None:
        """One step of the lanes `lanes` (row j of each argument is lane `lanes[j]`); `q` None without Q-values."""
        lanes = np.asarray(lanes)
        t = self.t[lanes]
        if t.max() >= self.capacity:
            self.arrays = {name: np.concatenate([a, np.zeros_like(a[:, : self.capacity])], axis=1) for name, a in self.arrays.items()}  # twice the steps
            self._views()
        if q is not None and "q" not in self.arrays:  # the copilot has Q-values: held from its first step on
            self.arrays["q"] = np.zeros((len(self.t), self.capacity, np.shape(q)[1]))
            self._views()
        row = lanes * self.capacity + t
        f = self.flat
        f["states"][row + lanes + 1] = states  # lane i's states start at row i * (capacity + 1)
        f["a_h"][row], f["a_r"][row], f["a_x"][row] = a_h, a_r, a_x
        f["src"][row] = [SOURCE_INDEX[s] for s in sources]
        f["rew"][row] = rewards
        if q is not None:
            f["q"][row] = q
        self.t[lanes] = t + 1

    def finish(self, lane: int, env, final_info: dict) -> Episode:
        """Lane `lane`'s episode, ended with the lander's `final_info` (`env`: the lane's `SharedLunarLander`)."""
        n = int(self.t[lane])
        a = {name: array[lane, : n + 1 if name == "states" else n] for name, array in self.arrays.items()}
        q = a["q"] if "q" in a else np.zeros((n, 0))
        return episode_of(env, final_info, self.seeds[lane], a["states"], a["a_h"], a["a_r"], a["a_x"], a["src"], a["rew"], q)
