"""The batched evaluation's recording: every lane's steps written into shared arrays, one numpy call a field a step.

`LaneRecorder` holds, for each lane, the current episode's states, actions,
sources, rewards and Q-values in preallocated (lanes, steps, ...) arrays; a step
of k lanes is seven fancy-indexed assignments, not k Python appends, and the
rows are not Python containers for the garbage collector to walk. When a
lane's episode ends, `finish` copies its rows out into an `Episode`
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
        """`capacity`: the steps held before the arrays grow."""
        action = ((2,), np.float64) if continuous else ((), np.int64)
        self.seeds = [0] * lanes
        self.t = np.zeros(lanes, dtype=np.int64)  # steps recorded in each lane's episode
        self.states = np.zeros((lanes, capacity + 1, obs_size), dtype=np.float32)
        self.fields = {  # name -> (lanes, capacity, ...) array
            "a_h": np.zeros((lanes, capacity) + action[0], action[1]),
            "a_r": np.zeros((lanes, capacity) + action[0], action[1]),
            "a_x": np.zeros((lanes, capacity) + action[0], action[1]),
            "src": np.zeros((lanes, capacity), np.int8),
            "rew": np.zeros((lanes, capacity), np.float64),
        }  # and "q", (lanes, capacity, Q-values a step), made by the first step that has Q-values

    def start(self, lane: int, seed: int, first_state: np.ndarray) -> None:
        self.seeds[lane] = seed
        self.t[lane] = 0
        self.states[lane, 0] = first_state

    def record(self, lanes: np.ndarray, a_h, a_r, a_x, sources: list[str], rewards: list[float], q, states: np.ndarray) -> None:
        """One step of the lanes `lanes` (an index array; row j of each argument is lane `lanes[j]`); `q` None without Q-values."""
        t = self.t[lanes]
        if t.max() >= self.fields["rew"].shape[1]:
            self._grow()
        row = (lanes, t)
        self.states[lanes, t + 1] = states
        values = {"a_h": a_h, "a_r": a_r, "a_x": a_x, "src": [SOURCE_INDEX[s] for s in sources], "rew": rewards}
        if q is not None:
            values["q"] = q
            if "q" not in self.fields:
                self.fields["q"] = np.zeros(self.fields["rew"].shape + (np.shape(q)[1],), np.float64)
        for name, value in values.items():
            self.fields[name][row] = value
        self.t[lanes] = t + 1

    def finish(self, lane: int, env, final_info: dict) -> Episode:
        """Lane `lane`'s episode, ended with the lander's `final_info` (`env`: the lane's `SharedLunarLander`)."""
        n = int(self.t[lane])
        f = {name: array[lane, :n] for name, array in self.fields.items()}
        f.setdefault("q", np.zeros((n, 0)))
        return episode_of(env, final_info, self.seeds[lane], self.states[lane, : n + 1], f["a_h"], f["a_r"], f["a_x"], f["src"], f["rew"], f["q"])

    def _grow(self) -> None:
        """Double the steps the arrays hold (a task whose episodes run longer than the capacity)."""
        self.states = np.concatenate([self.states, np.zeros_like(self.states[:, 1:])], axis=1)
        self.fields = {name: np.concatenate([a, np.zeros_like(a)], axis=1) for name, a in self.fields.items()}
