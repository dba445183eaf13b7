"""The `recorded` pilot: replays the pilot's actions of a recorded trial, episode by episode, on the same seeds.

It lives with the study's recordings that it reads; the pilot registry imports it
when it is first named (`pilots/base.py`), so `pilots/` imports nothing of the study's.
"""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np

from blendbench.actions import NO_COMMAND, NO_INPUT
from blendbench.errors import BlendbenchError
from blendbench.pilots.base import Pilot, register_pilot
from blendbench.study.recording import read_dataset


@register_pilot("recorded")
class RecordedPilot(Pilot):
    """Gives, step by step, the actions the recorded pilot gave in the episode with the same seed.

    `dataset` is a trial folder written by `blendbench-study run` (e.g.
    `study/P01/BL1-v0`). An episode is found by its seed: blendbench resets a
    pilot with a child stream of the episode seed, whose entropy is that seed.
    So run it with the trial's seed and at most its number of episodes, e.g.
    `blendbench pilot=recorded pilot.dataset=study/P01/BL1-v0 seed=<trial seed>`;
    another seed is an error that names the right one. The replay is open loop:
    under another arbitrator the lander goes elsewhere, but the person's inputs
    come at the same steps. When the recorded episode's actions run out (the
    replayed one lasts longer), the pilot gives no input (action 0, or the
    command (0, 0) on a continuous task).
    """

    def __init__(self, dataset: str | None = None):
        super().__init__()
        if dataset is None:
            raise BlendbenchError("pilot=recorded needs pilot.dataset=PATH: a trial folder written by blendbench-study run (e.g. study/P01/BL1-v0)")
        self.path = Path(dataset)
        self.trial_seed, self.actions = _pilot_actions(self.path.resolve())
        self.continuous = any(a.ndim == 2 for a in self.actions.values())  # a continuous task's commands
        self.no_input = list(NO_COMMAND) if self.continuous else NO_INPUT
        self._queue = iter(())

    def reset(self, seed=None):
        super().reset(seed)
        episode_seed = seed.entropy if isinstance(seed, np.random.SeedSequence) else seed
        if episode_seed not in self.actions:
            raise BlendbenchError(
                f"episode seed {episode_seed} is not in the recording {self.path}: it holds the {len(self.actions)} episodes "
                f"of seed={self.trial_seed}; run with seed={self.trial_seed} and episodes <= {len(self.actions)}"
            )
        self._queue = iter(self.actions[episode_seed].tolist())

    def act(self, observation):
        return next(self._queue, self.no_input)

    @classmethod
    def act_batch(cls, pilots, observations):
        """Each lane's next recorded action: (N,) int64, or (N, 2) commands."""
        actions = [p.act(o) for p, o in zip(pilots, observations)]
        return np.array(actions, dtype=np.float64 if pilots[0].continuous else np.int64)


@functools.lru_cache(maxsize=8)
def _pilot_actions(path: Path) -> tuple[int, dict[int, np.ndarray]]:
    """The trial's seed and each episode's pilot actions by episode seed (read once: a recording never changes)."""
    metadata, episodes = read_dataset(path)
    return metadata["blendbench"]["trial"]["seed"], {rec.episode.seed: rec.episode.pilot_actions for rec in episodes}
