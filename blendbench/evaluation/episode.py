"""Flying one episode: the pilot proposes, the copilot proposes, the arbitrator decides."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from blendbench.arbitrators import SOURCES
from blendbench.envs.shared_control import COPILOT, PILOT, SharedLunarLander
from blendbench.pilots import Pilot
from blendbench.seeding import PILOT_STREAM, child_seed

FPS = SharedLunarLander.metadata["render_fps"]


class QCopilot(Protocol):
    """What evaluation needs of a copilot: its Q-values for one observation of its view."""

    view: str

    def q_values(self, observation: np.ndarray) -> np.ndarray: ...


@dataclass
class Episode:
    """Everything that happened in one episode, one entry per step (states: one more, from reset)."""

    seed: int
    states: np.ndarray  # (T + 1, 9) the pilot's observations
    pilot_actions: np.ndarray  # (T,)
    copilot_actions: np.ndarray  # (T,)
    executed_actions: np.ndarray  # (T,)
    sources: np.ndarray  # (T,) index into arbitrators.SOURCES
    rewards: np.ndarray  # (T,)
    q_values: np.ndarray  # (T, 6)
    outcome: str  # crash, success or timeout
    on_pad: bool
    terrain: np.ndarray  # (11, 2) the ground polyline, normalised coordinates
    pad_bounds: tuple[float, float]
    params: dict[str, float] = field(default_factory=dict)  # the arbitrator's beta / alpha

    @property
    def steps(self) -> int:
        return len(self.executed_actions)

    @property
    def duration_s(self) -> float:
        return self.steps / FPS

    @property
    def total_reward(self) -> float:
        return float(self.rewards.sum())


class EpisodeRecorder:
    """Collects one episode's steps and turns them into an `Episode`."""

    _SOURCE_INDEX = {s: i for i, s in enumerate(SOURCES)}

    def __init__(self, seed: int, first_state: np.ndarray):
        self.seed = seed
        self.states, self.qs = [first_state], []
        self.steps: list[tuple[int, int, int, int, float]] = []  # (a_h, a_r, a_x, source index, reward) per step

    def record(self, pilot_action, copilot_action, executed_action, source, reward, q_values, state) -> None:
        self.steps.append((pilot_action, copilot_action, executed_action, self._SOURCE_INDEX[source], reward))
        self.qs.append(q_values)
        self.states.append(state)

    def finish(self, env: SharedLunarLander, final_info: dict) -> Episode:
        a_h, a_r, a_x, src, rew = zip(*self.steps)  # an episode has at least one step
        return Episode(
            seed=self.seed,
            states=np.array(self.states, dtype=np.float32),
            pilot_actions=np.array(a_h, dtype=np.int8),
            copilot_actions=np.array(a_r, dtype=np.int8),
            executed_actions=np.array(a_x, dtype=np.int8),
            sources=np.array(src, dtype=np.int8),
            rewards=np.array(rew, dtype=np.float64),
            q_values=np.array(self.qs, dtype=np.float32),
            outcome=final_info["outcome"],
            on_pad=bool(final_info["on_pad"]),
            terrain=env.lander.terrain(),
            pad_bounds=env.lander.pad_bounds(),
            params=env.arbitrator.params(),
        )


def start_episode(env: SharedLunarLander, pilot: Pilot, seed: int) -> EpisodeRecorder:
    """Reset the env and the pilot for episode `seed` (the arbitrator is reset by the env)."""
    obs, _ = env.reset(seed=seed)
    pilot.start_episode(child_seed(seed, PILOT_STREAM))
    return EpisodeRecorder(seed, obs[PILOT])


def run_episode(env: SharedLunarLander, pilot: Pilot, copilot: QCopilot, seed: int) -> Episode:
    """Fly one seeded episode through the PettingZoo API; the copilot acts greedily on its Q-values."""
    recorder = start_episode(env, pilot, seed)
    state = recorder.states[0]
    while True:
        pilot_action = pilot.act(state)
        q = copilot.q_values(env.copilot_observation(pilot_action))
        copilot_action = int(np.argmax(q))
        obs, rewards, terms, truncs, infos = env.step({PILOT: pilot_action, COPILOT: copilot_action}, q_values=q)
        info, state = infos[PILOT], obs[PILOT]
        recorder.record(pilot_action, copilot_action, info["executed_action"], info["source"], rewards[PILOT], q, state)
        if terms[PILOT] or truncs[PILOT]:
            return recorder.finish(env, info)
