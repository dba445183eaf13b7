"""Greedy episodes of a continuous copilot, and `keep=eval` for SAC: the kept weights chosen by them.

`greedy_episodes` flies `episodes` episodes at once, one lane each, episode k
reset with seed `seed + k`, the copilot's deterministic action tanh(loc) at
every step; it gives each episode's return, outcome and whether it came to rest on the pad. The benchmark of the
shipped copilots (benchmarks/continuous_copilots.py) flies the real tasks with
it, seeds 0-99.

During training (`keep=eval`), every `eval_interval` env steps (checked between
batches) and once when training stops, the current weights fly
`eval_episodes` such episodes of the training's own task and variant, from
`eval_seed` (1000000: never a training episode's seed); the kept weights are
those of the best mean greedy return, the first such on ties. The training's
random streams are not touched.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Callable

import numpy as np
import torch

from blendbench.copilots.sac.lanes import OUTCOMES, ContinuousLanes

MAX_STEPS = 1000  # an episode's time limit


def greedy_episodes(
    act: Callable[[np.ndarray], np.ndarray], task: str, flat: bool, episodes: int, seed: int, view: str = "paper"
) -> tuple[np.ndarray, list[str], np.ndarray]:
    """The returns (episodes,), outcomes and on-pad flags (episodes,) of `episodes` episodes flown by `act` ((N, 7) -> (N, 2);
    an expert's `view="full"`: (N, 9) -> (N, 2)), episode k seeded `seed + k`."""
    lanes = ContinuousLanes(task, episodes, seed, flat, max_steps=MAX_STEPS, view=view)
    returns, outcomes, on_pad = np.full(episodes, math.nan), np.zeros(episodes, dtype=np.int64), np.zeros(episodes, dtype=bool)
    tensordict = lanes.reset()
    for _ in range(MAX_STEPS):
        actions = np.asarray(act(tensordict["observation"].numpy().astype(np.float64)), dtype=np.float32)
        tensordict["action"] = torch.from_numpy(actions)
        stepped, tensordict = lanes.step_and_maybe_reset(tensordict)
        ended = stepped["next", "done"].reshape(-1).numpy() & np.isnan(returns)
        returns[ended] = stepped["next", "episode_return"].reshape(-1).numpy()[ended]
        outcomes[ended] = stepped["next", "outcome"].numpy()[ended]
        on_pad[ended] = stepped["next", "on_pad"].numpy()[ended]
        if not np.isnan(returns).any():
            break
    return returns, [OUTCOMES[code] for code in outcomes], on_pad


class EvalKeeper:
    """The evaluations of one SAC run (`scores`: (env_steps, mean greedy return, success rate)) and the best weights (`best`)."""

    def __init__(self, settings):
        self.settings = settings
        self.scores: list[tuple[int, float, float]] = []
        self.best: tuple[dict, int] | None = None  # (checkpoint state_dict, env_steps)
        self.best_score = -math.inf

    def due(self, env_steps: int) -> bool:
        """Whether an interval has been crossed since the last evaluation."""
        done = self.scores[-1][0] // self.settings.eval_interval if self.scores else 0
        return env_steps // self.settings.eval_interval > done

    def evaluate(self, act: Callable[[np.ndarray], np.ndarray], state_dict: Callable[[], dict], env_steps: int) -> float:
        """Score the current weights (`act`); keep `state_dict()` (a copy) if they are the best so far."""
        s = self.settings
        returns, outcomes, _ = greedy_episodes(act, s.task, s.flat, s.eval_episodes, s.eval_seed, s.observation)
        score = float(np.mean(returns))
        self.scores.append((env_steps, score, outcomes.count("success") / len(outcomes)))
        if score > self.best_score:
            self.best_score, self.best = score, (copy.deepcopy(state_dict()), env_steps)
        return score

    def metadata(self) -> dict:
        s = self.settings
        return {
            "interval_env_steps": s.eval_interval,
            "episodes": s.eval_episodes,
            "seeds": f"{s.eval_seed} + k, k < {s.eval_episodes}",
            "variant": "flat" if s.flat else "real",
            "kept_env_steps": None if self.best is None else self.best[1],
            "kept_score": None if self.best is None else round(self.best_score, 2),
            "scores": [[steps, round(score, 2), success] for steps, score, success in self.scores],  # env steps, mean return, success rate
        }
