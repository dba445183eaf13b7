"""Tiny training budgets and the CSV reader shared by the training tests."""

import csv

from blendbench.copilots.settings import TrainSettings

# a few hundred env steps: 2 landers, updates from the 2nd batch on
TINY = dict(max_env_steps=300, num_envs=2, frames_per_batch=64, learning_starts=64, batch_size=32, progress=False)


def tiny_settings(**changes) -> TrainSettings:
    """conf/train.yaml's settings on the TINY budget, with `changes`."""
    return TrainSettings.defaults().replace(**{**TINY, **changes})


def csv_rows(path) -> list[dict[str, str]]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))
