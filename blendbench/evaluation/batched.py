"""Many episodes in lockstep: one batched copilot forward pass per step for all lanes.

A lane is one env with its own pilot and arbitrator. Every step the lanes' pilot
actions are asked together (`Pilot.act_many`), the copilot's Q-values come from
one `q_values_batch` call, and the arbitration is asked together
(`Arbitrator.decide_many`). When a lane's episode ends it starts the next seed.

Each episode is reset exactly as `run_episode` resets it and its pilot and
arbitrator draw from the same per-episode streams, so the batched path gives the
same episodes, step for step, as flying them one at a time (`tests/test_batched.py`).
The envs are stepped in this process: on this machine a lander step (~43 µs, 18
of them Box2D's world step) is far cheaper than passing data to a subprocess
(perf-baselines.md, section 1). The lander is about three quarters of a batched
step; the rest is the copilot's forward pass, the pilots, resets and recording
(benchmarks/README.md, "Evaluation speed").
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from blendbench.arbitrators import Arbitrator
from blendbench.envs.observations import copilot_view_batch
from blendbench.envs.shared_control import SharedLunarLander
from blendbench.evaluation.episode import Episode, EpisodeRecorder, start_episode
from blendbench.pilots import Pilot


class _Lane:
    """One env with its own pilot and arbitrator, flying the episodes it is given one after another."""

    def __init__(self, env: SharedLunarLander, pilot: Pilot):
        self.env, self.pilot, self.arbitrator = env, pilot, env.arbitrator
        self.index = -1  # the running episode's position in `seeds`
        self.recorder: EpisodeRecorder | None = None

    def start(self, index: int, seed: int) -> None:
        self.index = index
        self.recorder = start_episode(self.env, self.pilot, seed)

    def step(self, a_h: int, a_r: int, a_x: int, source: str, q: np.ndarray) -> Episode | None:
        """Step the env with the decided action `a_x` and record the step; the Episode when that step ended it."""
        reward, terminated, truncated, info = self.env.execute(a_h, a_x)
        self.recorder.record(a_h, a_r, a_x, source, reward, q, self.env.state())
        if terminated or truncated:
            return self.recorder.finish(self.env, info)
        return None


def run_episodes_batched(
    make_env: Callable[[], SharedLunarLander],
    make_pilot: Callable[[], Pilot],
    copilot,
    seeds: Sequence[int],
    lanes: int = 16,
    on_episode: Callable[[Episode], None] | None = None,
) -> list[Episode]:
    """The episodes of `seeds`, in order, flown `lanes` at a time."""
    pending = list(enumerate(seeds))[::-1]
    active = []
    for _ in range(min(lanes, len(seeds))):
        lane = _Lane(make_env(), make_pilot())
        lane.start(*pending.pop())
        active.append(lane)
    episodes: list[Episode | None] = [None] * len(seeds)
    emitted = 0  # episodes reach `on_episode` in seed order, as they do one at a time
    while active:
        for lane, episode in _step_lanes(active, copilot):
            episodes[lane.index] = episode
            if pending:
                lane.start(*pending.pop())
            else:
                active.remove(lane)
        while emitted < len(episodes) and episodes[emitted] is not None:
            if on_episode is not None:
                on_episode(episodes[emitted])
            emitted += 1
    return episodes


def _step_lanes(lanes: list[_Lane], copilot) -> list[tuple[_Lane, Episode]]:
    """One step of every lane: pilots, copilot and arbitrators asked once for all; the lanes whose episode ended, with it."""
    states = np.array([lane.env.state() for lane in lanes])  # (N, 9); np.array is ~4x faster than np.stack here
    pilot_actions = type(lanes[0].pilot).act_many([lane.pilot for lane in lanes], states)
    q = copilot.q_values_batch(copilot_view_batch(lanes[0].env.copilot_obs, states, pilot_actions))
    copilot_actions = q.argmax(axis=1)
    arbitrators: list[Arbitrator] = [lane.arbitrator for lane in lanes]
    executed, sources = type(arbitrators[0]).decide_many(arbitrators, pilot_actions, copilot_actions, q)
    a_h, a_r, a_x = np.asarray(pilot_actions).tolist(), copilot_actions.tolist(), np.asarray(executed).tolist()  # Python ints
    decided = zip(lanes, a_h, a_r, a_x, sources, q)
    return [(lane, episode) for lane, *step in decided if (episode := lane.step(*step)) is not None]
