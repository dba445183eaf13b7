"""Greedy episodes of a continuous copilot, and SAC's `keep=eval` keeper (`common/keeper.py`) flying them.

`greedy_episodes` flies `episodes` episodes at once, one lane each, episode k
reset with seed `seed + k`, the copilot's deterministic action tanh(loc) at
every step; it gives each episode's return, outcome and whether it came to rest
on the pad. The benchmark of the shipped copilots
(experiments/continuous_copilots.py) flies the real tasks with it, seeds 0-99.
During training its score rows also hold the success rate.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import torch
from tensordict import TensorDict

from blendbench.copilots.common.keeper import MAX_STEPS, EvalKeeper, first_episodes
from blendbench.copilots.sac.lanes import OUTCOMES, ContinuousLanes

Act = Callable[[np.ndarray], np.ndarray]  # observations (N, d) float64 -> commands (N, 2)


def greedy_episodes(act: Act, task: str, flat: bool, episodes: int, seed: int, view: str = "paper") -> tuple[np.ndarray, list[str], np.ndarray]:
    """The returns (episodes,), outcomes and on-pad flags (episodes,) of `episodes` episodes flown by `act` ((N, 7) -> (N, 2);
    an expert's `view="full"`: (N, 9) -> (N, 2)), episode k seeded `seed + k`."""
    lanes = ContinuousLanes(task, episodes, seed, flat, max_steps=MAX_STEPS, view=view)

    def policy(tensordict: TensorDict) -> TensorDict:
        actions = np.asarray(act(tensordict["observation"].numpy().astype(np.float64)), dtype=np.float32)
        tensordict["action"] = torch.from_numpy(actions)
        return tensordict

    found = first_episodes(lanes, policy, ["episode_return", "outcome", "on_pad"])
    return found["episode_return"], [OUTCOMES[code] for code in found["outcome"]], found["on_pad"]


def eval_keeper(settings) -> EvalKeeper:
    """The keeper of a SAC run of `settings` (SACSettings): its score rows end with the greedy episodes' success rate."""
    s = settings

    def greedy(act: Act) -> tuple[np.ndarray, list[float]]:
        returns, outcomes, _ = greedy_episodes(act, s.task, s.flat, s.eval_episodes, s.eval_seed, s.observation)
        return returns, [outcomes.count("success") / len(outcomes)]

    return EvalKeeper(settings, greedy, {"variant": "flat" if s.flat else "real"})
