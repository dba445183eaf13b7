"""DDQN's greedy episodes, and its `keep=eval` keeper (`common/keeper.py`) flying them.

Greedy: ε = 0; with a pilot in the loop, under the training's arbitration; on
the training's task and variant.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from blendbench.copilots.common.keeper import EvalKeeper, first_episodes
from blendbench.copilots.ddqn.lanes import TrainingLanes
from blendbench.copilots.ddqn.policy import LanePolicy
from blendbench.networks.network import Layers
from blendbench.tasks import LANDER, Task


def greedy_returns(
    acting: Layers, view: str, flat: bool, pilot: Mapping | None, alpha: float | None, episodes: int, seed: int, task: str | Task = LANDER,
) -> np.ndarray:
    """The returns of `episodes` greedy episodes of the weights `acting` on `task`, episode k reset with seed `seed + k`."""
    lanes = TrainingLanes(view, episodes, seed, flat, pilot, alpha, task)
    policy = LanePolicy(acting, alpha, np.random.default_rng(seed))
    policy.epsilon = 0.0  # greedy: the rng is never drawn from
    return first_episodes(lanes, policy, ["episode_return"])["episode_return"]


def eval_keeper(settings, view: str, pilot: Mapping | None) -> EvalKeeper:
    """The keeper of a DDQN run of `settings` (TrainSettings) seeing `view`, with `pilot` in the loop or none."""
    s = settings

    def greedy(acting: Layers) -> tuple[np.ndarray, list]:
        return greedy_returns(acting, view, s.flat, pilot, s.alpha, s.eval_episodes, s.eval_seed, s.task), []

    return EvalKeeper(settings, greedy)
