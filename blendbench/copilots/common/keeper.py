"""`keep=eval`: the kept weights chosen by greedy episodes on held-out seeds, at fixed intervals (DDQN's and SAC's alike).

Every `eval_interval` env steps (checked between batches) and once when
training stops, the current weights fly `eval_episodes` greedy episodes of the
training's own task and variant, in lanes of their own, episode k reset with
seed `eval_seed + k` (1000000 + k by default: never a training episode's, which
continue each training lane's own RNG from `seed + i`): the same episodes every
time. The kept weights are those of the best mean greedy return, the first such
on ties; the training's own random streams are not touched, so the run is the
one `keep=best` would fly. How an algorithm flies its greedy episodes is its
own (`ddqn/greedy.py`, `sac/greedy.py`); `first_episodes` is the loop both use.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Callable, Sequence

import numpy as np
from tensordict import TensorDict

from blendbench.copilots.common.lanes import Lanes

MAX_STEPS = 1000  # an episode's time limit (SharedControlCore's max_steps)


def first_episodes(lanes: Lanes, policy: Callable[[TensorDict], TensorDict], keys: Sequence[str]) -> dict[str, np.ndarray]:
    """Fly every lane's first episode with `policy`; the `next` values of `keys` at each one's last step, (lanes,) each."""
    ended = np.zeros(lanes.batch_size[0], dtype=bool)
    found: dict[str, np.ndarray] = {}
    tensordict = lanes.reset()
    for _ in range(MAX_STEPS):
        stepped, tensordict = lanes.step_and_maybe_reset(policy(tensordict))
        now = stepped["next", "done"].reshape(-1).numpy() & ~ended
        for key in keys:
            values = stepped["next", key].reshape(-1).numpy()
            found.setdefault(key, np.zeros_like(values))[now] = values[now]
        ended |= now
        if ended.all():
            break
    return found


class EvalKeeper:
    """The evaluations of one run (`scores`: env steps, mean greedy return, then `greedy`'s further values) and the best weights.

    `greedy(weights)` flies the run's greedy episodes with the acting `weights` and gives their returns and the further
    values of a score row (SAC's: the success rate); `about` is what the metadata says of them beyond the seeds.
    """

    def __init__(self, settings, greedy: Callable[[object], tuple[np.ndarray, list[float]]], about: dict | None = None):
        self.settings, self.greedy, self.about = settings, greedy, about or {}
        self.scores: list[tuple] = []
        self.best: tuple | None = None  # (state_dict, the `at` it was scored at), as keep=best's
        self.best_score = -math.inf
        self.best_env_steps: int | None = None

    def due(self, env_steps: int) -> bool:
        """Whether an interval has been crossed since the last evaluation."""
        done = self.scores[-1][0] // self.settings.eval_interval if self.scores else 0
        return env_steps // self.settings.eval_interval > done

    def evaluate(self, weights, state_dict: Callable[[], dict], env_steps: int, at: int) -> float:
        """Score the acting `weights`; keep a copy of `state_dict()` and `at` (the run's episodes or env steps) if they are the best so far."""
        returns, further = self.greedy(weights)
        score = float(np.mean(returns))
        self.scores.append((env_steps, score, *further))
        if score > self.best_score:
            self.best_score, self.best_env_steps = score, env_steps
            self.best = (copy.deepcopy(state_dict()), at)
        return score

    def metadata(self) -> dict:
        s = self.settings
        return {
            "interval_env_steps": s.eval_interval,
            "episodes": s.eval_episodes,
            "seeds": f"{s.eval_seed} + k, k < {s.eval_episodes}",
            **self.about,
            "kept_env_steps": self.best_env_steps,
            "kept_score": None if self.best_env_steps is None else round(self.best_score, 2),
            "scores": [[steps, round(score, 2), *further] for steps, score, *further in self.scores],
        }
