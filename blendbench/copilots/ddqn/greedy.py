"""`keep=eval`: choosing the kept weights by greedy episodes on held-out seeds, at fixed intervals.

Every `eval_interval` env steps (checked between batches) and once when training
stops, the current weights fly `eval_episodes` greedy episodes (ε = 0; with a
pilot in the loop, under the training's arbitration) on the training's task, in lanes of their own,
episode k reset with seed `eval_seed + k`: the same episodes every time, none of
them a training episode (those continue each training lane's own RNG from
`seed + i`). The kept weights are those of the best mean greedy return, the
first such on ties; the training's own random streams are not touched, so the
run is the one `keep=best` would fly.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Mapping

import numpy as np

from blendbench.copilots.ddqn.policy import LanePolicy
from blendbench.copilots.ddqn.lanes import TrainingLanes
from blendbench.networks.network import Layers
from blendbench.tasks import LANDER, Task

MAX_STEPS = 1000  # an episode's time limit (SharedControlCore's max_steps)


def greedy_returns(
    acting: Layers, view: str, flat: bool, pilot: Mapping | None, alpha: float | None, episodes: int, seed: int, task: str | Task = LANDER,
) -> np.ndarray:
    """The returns of `episodes` greedy episodes of the weights `acting` on `task`, episode k reset with seed `seed + k`."""
    lanes = TrainingLanes(view, episodes, seed, flat, pilot, alpha, task)
    policy = LanePolicy(acting, alpha, np.random.default_rng(seed))
    policy.epsilon = 0.0  # greedy: the rng is never drawn from
    returns = np.full(episodes, math.nan)
    tensordict = lanes.reset()
    for _ in range(MAX_STEPS):
        stepped, tensordict = lanes.step_and_maybe_reset(policy(tensordict))
        ended = stepped["next", "done"].reshape(-1).numpy() & np.isnan(returns)
        returns[ended] = stepped["next", "episode_return"].reshape(-1).numpy()[ended]
        if not np.isnan(returns).any():
            break
    return returns


class EvalKeeper:
    """The evaluations of one run (`scores`: (env_steps, mean greedy return)) and the best weights so far (`best`)."""

    def __init__(self, settings, view: str, pilot: Mapping | None):
        self.settings, self.view, self.pilot = settings, view, pilot
        self.scores: list[tuple[int, float]] = []
        self.best: tuple | None = None  # (state_dict, episodes), as keep=best's
        self.best_score = -math.inf
        self.best_env_steps: int | None = None

    def due(self, env_steps: int) -> bool:
        """Whether an interval has been crossed since the last evaluation."""
        done = self.scores[-1][0] // self.settings.eval_interval if self.scores else 0
        return env_steps // self.settings.eval_interval > done

    def evaluate(self, acting: Layers, state_dict, env_steps: int, episodes: int) -> float:
        """Score the current weights (`acting`, numpy views of `state_dict`); keep a copy if they are the best so far."""
        s = self.settings
        score = float(np.mean(greedy_returns(acting, self.view, s.flat, self.pilot, s.alpha, s.eval_episodes, s.eval_seed, s.task)))
        self.scores.append((env_steps, score))
        if score > self.best_score:
            self.best_score, self.best_env_steps = score, env_steps
            self.best = (copy.deepcopy(state_dict), episodes)
        return score

    def metadata(self) -> dict:
        s = self.settings
        return {
            "interval_env_steps": s.eval_interval,
            "episodes": s.eval_episodes,
            "seeds": f"{s.eval_seed} + k, k < {s.eval_episodes}",
            "kept_env_steps": self.best_env_steps,
            "kept_score": None if self.best_env_steps is None else round(self.best_score, 2),
            "scores": [[steps, round(score, 2)] for steps, score in self.scores],
        }
