"""The `recorded` pilot: replays the pilot's actions of a recorded trial, episode by episode, on the same seeds.

It lives with the study's recordings that it reads; the pilot registry imports it
when it is first named (`pilots/base.py`), so `pilots/` imports nothing of the study's.
"""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np

from blendbench.errors import BlendbenchError
from blendbench.pilots.base import EVERY_TASK, Pilot, no_input, register_pilot
from blendbench.study.recording import read_dataset, task_of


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
    command (0, 0) on a continuous task). It flies the task the trial flew, and
    only that one.
    """

    tasks = EVERY_TASK

    def __init__(self, dataset: str | None = None):
        super().__init__()
        if dataset is None:
            raise BlendbenchError("pilot=recorded needs pilot.dataset=PATH: a trial folder written by blendbench-study run (e.g. study/P01/BL1-v0)")
        self.path = Path(dataset)
        self.recorded_task, self.trial_seed, self.actions = _pilot_actions(self.path.resolve())
        self._queue = iter(())

    def check_task(self) -> None:
        if self.task.name != self.recorded_task:
            raise BlendbenchError(f"the recording {self.path} flew env={self.recorded_task}: replay it with env={self.recorded_task}, not env={self.task.name}")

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
        action = next(self._queue, None)
        return no_input(self.task) if action is None else action


@functools.lru_cache(maxsize=8)
def _pilot_actions(path: Path) -> tuple[str, int, dict[int, np.ndarray]]:
    """The trial's task and seed, and each episode's pilot actions by episode seed (read once: a recording never changes)."""
    metadata, episodes = read_dataset(path)
    trial = metadata["blendbench"]
    return task_of(trial.get("env", {})).name, trial["trial"]["seed"], {rec.episode.seed: rec.episode.pilot_actions for rec in episodes}
