"""Many episodes in lockstep: one batched copilot forward pass per step for all lanes.

A lane is one env with its own pilot and arbitrator. Every step the lanes' pilot
actions are asked together (`Pilot.act_many`), the copilot's Q-values come from
one `q_values_batch` call, and the arbitration is asked together
(`Arbitrator.decide_many`). When a lane's episode ends it starts the next seed.

Each episode is reset exactly as `run_episode` resets it and its pilot and
arbitrator draw from the same per-episode streams, so the batched path gives the
same episodes, step for step, as flying them one at a time (`tests/test_batched.py`).
The envs are stepped in this process: on this machine a Box2D step (~40 µs) is
far cheaper than passing data to a subprocess (perf-baselines.md, section 1).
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
    def __init__(self, env: SharedLunarLander, pilot: Pilot):
        self.env, self.pilot = env, pilot
        self.index = -1
        self.recorder: EpisodeRecorder | None = None

    def start(self, index: int, seed: int) -> None:
        self.index = index
        self.recorder = start_episode(self.env, self.pilot, seed)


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
    view = active[0].env.copilot_obs if active else "paper"
    while active:
        states = np.stack([lane.env.state() for lane in active])
        pilot_actions = type(active[0].pilot).act_many([lane.pilot for lane in active], states)
        q = copilot.q_values_batch(copilot_view_batch(view, states, pilot_actions))
        copilot_actions = q.argmax(axis=1)
        arbitrators: list[Arbitrator] = [lane.env.arbitrator for lane in active]
        executed, sources = type(arbitrators[0]).decide_many(arbitrators, pilot_actions, copilot_actions, q)
        still_active = []
        for i, lane in enumerate(active):
            episode = _step_lane(lane, int(pilot_actions[i]), int(copilot_actions[i]), int(executed[i]), sources[i], q[i])
            if episode is None:
                still_active.append(lane)
                continue
            episodes[lane.index] = episode
            if pending:
                lane.start(*pending.pop())
                still_active.append(lane)
        active = still_active
        while emitted < len(episodes) and episodes[emitted] is not None:
            if on_episode is not None:
                on_episode(episodes[emitted])
            emitted += 1
    return episodes


def _step_lane(lane: _Lane, a_h: int, a_r: int, a_x: int, source: str, q: np.ndarray) -> Episode | None:
    """Step one lane with the decided action and record it; its Episode when that step ended it."""
    reward, terminated, truncated, info = lane.env.execute(a_h, a_x)
    lane.recorder.record(a_h, a_r, a_x, source, reward, q, lane.env.state())
    if terminated or truncated:
        return lane.recorder.finish(lane.env, info)
    return None
