"""The training log: every finished episode's return, the running 100-episode mean, and the CSV."""

from __future__ import annotations

import csv
import math
import time

import numpy as np
from tensordict import TensorDictBase

from blendbench.copilots.checkpoint import atomic_write

WINDOW = 100  # the paper's criterion averages the last 100 episodes
COLUMNS = ("episode", "env_steps", "return", "mean100", "epsilon", "wall_s")


class TrainingLog:
    """Episodes in the order they ended, read from the collector's time-major batches."""

    def __init__(self):
        self.returns: list[float] = []
        self.rows: list[tuple] = []
        self.env_steps = 0
        self._start = time.perf_counter()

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

    def add(self, batch: TensorDictBase, epsilon: float) -> int:
        """Record the episodes that end in `batch` (flat, time-major, with RewardSum's `episode_reward`).

        Returns how many ended. An episode's `env_steps` counts the frames
        collected up to and including its last one.
        """
        ends = batch["next", "done"].reshape(-1)
        returns = batch["next", "episode_reward"].reshape(-1)[ends].tolist()
        end_steps = (self.env_steps + 1 + ends.nonzero().reshape(-1)).tolist()
        wall_s = self.wall_s
        for episode_return, steps in zip(returns, end_steps):
            self.returns.append(episode_return)
            self.rows.append((self.episodes, steps, round(episode_return, 2), round(self.mean100, 2), round(epsilon, 4), round(wall_s, 1)))
        self.env_steps += batch.numel()
        return len(returns)

    def write_csv(self, path) -> None:
        """Write one row per episode (COLUMNS), atomically."""

        def write(file):
            writer = csv.writer(file)
            writer.writerow(COLUMNS)
            writer.writerows(self.rows)

        atomic_write(path, write, mode="w")
