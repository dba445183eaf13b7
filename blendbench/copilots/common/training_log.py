"""The training log: every finished episode's return, the running 100-episode mean, and the CSV."""

from __future__ import annotations

import csv
import math
import time

import numpy as np

from blendbench.files import atomic_write

WINDOW = 100  # the paper's criterion averages the last 100 episodes
COLUMNS = ("episode", "env_steps", "return", "mean100", "epsilon", "wall_s")


class TrainingLog:
    """Episodes in the order they ended; `previous` continues a resumed run's log (`TrainingLog.state`).

    `columns` names the CSV's columns; the fifth is the exploration value `add` is given (SAC's log calls it alpha).
    """

    columns = COLUMNS

    def __init__(self, previous: dict | None = None):
        previous = previous or {"returns": [], "rows": [], "env_steps": 0, "wall_s": 0.0}
        self.returns: list[float] = list(previous["returns"])
        self.rows: list[tuple] = [tuple(row) for row in previous["rows"]]
        self.env_steps = int(previous["env_steps"])
        self._start = time.perf_counter() - float(previous["wall_s"])

    @property
    def episodes(self) -> int:
        return len(self.returns)

    @property
    def mean100(self) -> float:
        """The mean return of the last 100 episodes (of all of them while fewer; nan before the first)."""
        return float(np.mean(self.returns[-WINDOW:])) if self.returns else math.nan

    @property
    def full_window(self) -> bool:
        """Whether 100 episodes have ended, so that `mean100` is the paper's criterion."""
        return self.episodes >= WINDOW

    @property
    def wall_s(self) -> float:
        return time.perf_counter() - self._start

    def add(self, done: np.ndarray, returns: list[float], epsilon: float) -> int:
        """Record one lockstep step of all lanes: `done` (N,) flags the lanes whose episode ended, with `returns`.

        Lanes count as stepped in order, so an episode's `env_steps` counts the
        frames up to and including its last one. Returns how many ended.
        """
        end_steps = (self.env_steps + 1 + np.flatnonzero(done)).tolist()
        wall_s = self.wall_s
        for episode_return, steps in zip(returns, end_steps):
            self.returns.append(episode_return)
            self.rows.append((self.episodes, steps, round(episode_return, 2), round(self.mean100, 2), round(epsilon, 4), round(wall_s, 1)))
        self.env_steps += len(done)
        return len(returns)

    def state(self) -> dict:
        """What a resumed run needs to continue this log."""
        return {"returns": self.returns, "rows": self.rows, "env_steps": self.env_steps, "wall_s": self.wall_s}

    def write_csv(self, path) -> None:
        """Write one row per episode (COLUMNS), atomically."""

        def write(file):
            writer = csv.writer(file)
            writer.writerow(self.columns)
            writer.writerows(self.rows)

        atomic_write(path, write, mode="w")
