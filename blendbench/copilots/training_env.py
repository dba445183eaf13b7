"""The landers an agent trains on: a batch stepped in lockstep in this process, seen through the agent's view.

| view | size | agent |
|---|---|---|
| `paper` | 7 | the paper's copilot (flies alone) |
| `reddy` | 15 | Reddy et al.'s copilot: the pad's x masked, a one-hot of the pilot's action (a pilot in the loop) |
| `full` | 9 | the trained pilot: everything, pad included |

With a pilot in the loop every lane has its own copy, asked exactly once per
state, batched (`Pilot.act_many`), on the full state (the pilot is never blind);
its action is the one-hot of that state's observation and the one the copilot
blends with. The landers are stepped here rather than in subprocesses: a Box2D
step (~40 µs) is far cheaper than passing data between processes
(reference/perf-baselines.md, section 1).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from blendbench.envs.lunar_lander import NO_INPUT, BlendLunarLander
from blendbench.envs.observations import VIEW_SIZES, check_view, copilot_view_batch
from blendbench.errors import BlendbenchError
from blendbench.pilots import make_pilot

FULL = "full"  # the pilot's own view: all 9 values


def observation_size(view: str) -> int:
    """How many values the agent of `view` observes."""
    return 9 if view == FULL else VIEW_SIZES[check_view(view)]


def check_pilot_in_the_loop(view: str, pilot: Mapping | None, alpha: float | None) -> None:
    """A one-line error unless the view and the pilot go together: Reddy's view needs one, the others none."""
    if view == "reddy" and pilot is None:
        raise BlendbenchError("observation 'reddy' needs a pilot in the loop: train it with agent=reddy_<pilot> (or give pilot=...)")
    if view != "reddy" and pilot is not None:
        raise BlendbenchError(f"pilot={pilot.get('name')} is not allowed with observation '{view}': only Reddy's copilot trains with a pilot")
    if alpha and pilot is None:
        raise BlendbenchError(f"alpha={alpha} is not allowed without a pilot in the loop: Q-value blending needs the pilot's action")


@dataclass
class LaneStep:
    """One lockstep step of every lane."""

    next_observations: np.ndarray  # (N, d): the state each action led to (the last one of an ended episode)
    rewards: np.ndarray  # (N,)
    terminated: np.ndarray  # (N,) bool: crashed, out of bounds or came to rest (no bootstrapping)
    done: np.ndarray  # (N,) bool: terminated or timed out; that lane has started its next episode
    returns: list[float]  # the returns of the episodes that ended, in lane order


class TrainingLanes:
    """`num_envs` landers; lander i is reset with `seed + i` once and then continues its own RNG."""

    def __init__(self, view: str, num_envs: int, seed: int, flat: bool, pilot: Mapping | None = None):
        observation_size(view)
        self.view = view
        self.envs = [BlendLunarLander(flat=flat) for _ in range(num_envs)]
        self.pilots = [make_pilot(pilot) for _ in range(num_envs)] if pilot is not None else None
        self.rng = np.random.default_rng(seed)  # the pilots' episode seeds
        self.states = np.stack([env.reset(seed=seed + i)[0] for i, env in enumerate(self.envs)])
        self.returns = np.zeros(num_envs)
        self.pilot_actions = self._new_pilot_episodes(np.arange(num_envs))

    @property
    def observations(self) -> np.ndarray:
        """What the agent sees of the current states, (N, d)."""
        return self._view(self.states, self.pilot_actions)

    def step(self, actions: np.ndarray) -> LaneStep:
        """Step lane i with `actions[i]`; lanes whose episode ended start the next one."""
        n = len(self.envs)
        states, rewards = np.empty_like(self.states), np.empty(n)
        terminated, done = np.zeros(n, dtype=bool), np.zeros(n, dtype=bool)
        for i, (env, action) in enumerate(zip(self.envs, actions)):
            states[i], rewards[i], terminated[i], truncated, _ = env.step(int(action))
            done[i] = terminated[i] or truncated
        self.returns += rewards
        pilot_actions = self._ask_pilots(np.arange(n), states)
        step = LaneStep(self._view(states, pilot_actions), rewards, terminated, done, self.returns[done].tolist())
        ended = np.flatnonzero(done)
        for i in ended:
            states[i] = self.envs[i].reset()[0]
            self.returns[i] = 0.0
        self.states = states
        if len(ended):
            pilot_actions[ended] = self._new_pilot_episodes(ended)
        self.pilot_actions = pilot_actions
        return step

    def _new_pilot_episodes(self, lanes: np.ndarray) -> np.ndarray:
        """Reset the pilots of `lanes` for a new episode and ask them about its first state."""
        if self.pilots is not None:
            for i in lanes:
                self.pilots[i].reset(int(self.rng.integers(2**63)))
        return self._ask_pilots(lanes, self.states[lanes])

    def _ask_pilots(self, lanes: np.ndarray, states: np.ndarray) -> np.ndarray:
        if self.pilots is None:
            return np.full(len(lanes), NO_INPUT, dtype=np.int64)
        pilots = [self.pilots[i] for i in lanes]
        return np.asarray(type(pilots[0]).act_many(pilots, states), dtype=np.int64)

    def _view(self, states: np.ndarray, pilot_actions: np.ndarray) -> np.ndarray:
        if self.view == FULL:
            return states.astype(np.float32)
        return np.asarray(copilot_view_batch(self.view, states, pilot_actions), dtype=np.float32)
