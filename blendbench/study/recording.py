"""A trial's recording: every step of every episode as a Minari dataset, stamped with wall-clock and LSL time.

The study folder is a Minari datasets root: trial `BL1` of participant `P01` is
the dataset `P01/BL1-v0` in `<study>/P01/BL1-v0/data` (a name Minari does not
allow is changed: `A0.3` -> `A0_3-v0`). So Minari's own tools read it:

    MINARI_DATASETS_PATH=study minari list local
    minari.load_dataset("P01/BL1-v0")       # with MINARI_DATASETS_PATH=study

One episode of T steps holds Minari's arrays:

| array | shape | content |
|---|---|---|
| `observations` | (T+1, obs size) | the pilot's observations, the reset one first (9 values, 10 on the reacher: `tasks.py`) |
| `actions` | (T,) or (T, 2) | the executed action (what the lander got): a 6-way action, or a [main, lateral] command |
| `rewards`, `terminations`, `truncations` | (T,) | as the lander returned them |
| `infos[key]` | (T+1, ...) | Minari's convention: entry 0 comes from the reset, entry t+1 from step t |

The infos keys: `pilot_action`, `copilot_action` (-1 at the reset; a command's
two values, NaN at the reset), `source` (`pilot`, `copilot` or `blend`; '' at
the reset), `q_values` (the copilot's 6, NaN at the reset; left out for a copilot without them), `outcome` ('' until the last entry: crash, success or
timeout), `wall_time` (`time.time()`, s) and `lsl_time` (`pylsl.local_clock()`,
s: the clock the physiology is stamped in). The times of entry t+1 are taken
when the pilot's action for step t is known, just before the step runs; entry
0's at the reset.

Each episode's Minari metadata adds `outcome`, `on_pad`, the `terrain`, the
`pad_bounds` (NaN on the reacher) and the arbitrator's `params`; the dataset's metadata adds
`source` (`human` or `simulated`) and `blendbench`: the trial's record, whose
`env` names the task the trial flew (`env.name`; the environment Minari recovers is that task's lander).
"""

from __future__ import annotations

import contextlib
import dataclasses
import os
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium
import numpy as np

from blendbench import __version__
from blendbench.arbitrators import SOURCES
from blendbench.envs.landers import LANDER_KEYS
from blendbench.errors import BlendbenchError
from blendbench.evaluation.episode import Episode
from blendbench.provenance import git_commit
from blendbench.pilots import Pilot
from blendbench.study import recording_checks as checks
from blendbench.tasks import Task, get_task

RESET = -1  # the action entries of the reset


def stamp() -> tuple[float, float]:
    """(wall-clock time, LSL time) now."""
    import pylsl

    return time.time(), pylsl.local_clock()


class StampedPilot(Pilot):
    """Wraps a participant's pilot: notes the time of its reset and of each action it gives (entry t+1 for step t).

    Every participant meets the same episodes, so a simulated pilot would act the
    same for all of them; the wrapper gives the pilot a stream of its own per
    participant (the episode's pilot stream, spawned once more with the
    participant's index). The stream's entropy stays the episode seed, which is
    what the `recorded` pilot looks episodes up by.
    """

    def __init__(self, pilot: Pilot, participant: int = 0):
        super().__init__()
        self.pilot = pilot
        self.participant = participant
        self.stamps: list[tuple[float, float]] = []

    def reset(self, seed=None):
        if isinstance(seed, np.random.SeedSequence):
            seed = np.random.SeedSequence(seed.entropy, spawn_key=(*seed.spawn_key, self.participant))
        self.pilot.start_episode(seed)
        self.stamps = [stamp()]

    def act(self, observation):
        action = self.pilot.act(observation)
        self.stamps.append(stamp())
        return action


@dataclass
class RecordedEpisode:
    """An episode and the times of its reset and steps, shape (T+1,) each."""

    episode: Episode
    wall_time: np.ndarray
    lsl_time: np.ndarray

    @classmethod
    def stamped(cls, episode: Episode, stamps: Sequence[tuple[float, float]]) -> RecordedEpisode:
        times = np.asarray(stamps, dtype=np.float64)
        return cls(episode, times[:, 0], times[:, 1])


def task_of(env_config: Mapping[str, Any]) -> Task:
    """The task of a trial's env config (a recording from before tasks flew the discrete lander)."""
    return get_task(env_config.get("name", "lunarlander"))


def lander_spec(env_config: Mapping[str, Any]) -> gymnasium.envs.registration.EnvSpec:
    """The gymnasium spec that rebuilds the lander the trial flew (`dataset.recover_environment()`): its task's, with its settings."""
    spec = gymnasium.spec(task_of(env_config).lander_id)
    kwargs = {**spec.kwargs, **{key: env_config[key] for key in LANDER_KEYS if key in env_config}}  # the id's own (continuous) kept
    return dataclasses.replace(spec, kwargs=kwargs)


def write_dataset(root: Path, dataset_id: str, episodes: Sequence[RecordedEpisode], env_config: Mapping[str, Any],
                  record: Mapping[str, Any], source: str, author: str) -> Path:
    """Write the Minari dataset `dataset_id` under `root`; `record` is the trial's record, `source` human or simulated."""
    import minari

    spec = lander_spec(env_config)
    with _datasets_root(root):
        dataset = minari.create_dataset_from_buffers(
            dataset_id,
            [_buffer(i, rec) for i, rec in enumerate(episodes)],
            env=spec,
            eval_env=spec,
            algorithm_name=f"{record['pilot']['name']} pilot + {record['copilot']['name']} copilot, arbitrator {record['trial']['arbitrator']}",
            author=author,
            author_email="",
            code_permalink=f"blendbench {__version__} (commit {git_commit()})",
            description=f"blendbench study, participant {record['participant']}, trial {record['trial']['name']} ({source} pilot)",
            data_format="arrow",
        )
    dataset.storage.update_metadata({"source": source, "blendbench": dict(record)})
    dataset.storage.update_episode_metadata([_episode_metadata(rec.episode) for rec in episodes], range(len(episodes)))
    return root / dataset_id


def read_dataset(path: Path) -> tuple[dict[str, Any], list[RecordedEpisode]]:
    """A trial `write_dataset` wrote (its folder, or the `data` folder in it): the dataset metadata and the episodes.

    Every file is checked as it is read (`recording_checks.py`): a damaged or foreign one is one line naming it.
    """
    import minari

    data = path / "data" if (path / "data").is_dir() else path
    if not (data / "metadata.json").is_file():
        raise BlendbenchError(f"no trial recording at {path}: expected a folder written by blendbench-study run (with data/metadata.json)")
    metadata = checks.checked_metadata(data)
    task = task_of(metadata["blendbench"].get("env", {}))
    checks.check_spaces(data / "metadata.json", metadata, task)
    storage = minari.MinariDataset(data).storage
    return storage.metadata, [_read_episode(storage, data, index, task) for index in range(metadata["total_episodes"])]


def _read_episode(storage, data: Path, index: int, task: Task) -> RecordedEpisode:
    """Episode `index` of the dataset at `data`, its metadata and steps checked."""
    meta = checks.episode_metadata(data, index)
    return _recorded(checks.arrow_episode(storage, data, index), meta, task)


@contextlib.contextmanager
def _datasets_root(root: Path):
    """Minari writes under $MINARI_DATASETS_PATH; point it at `root` (absolute: minari 0.5.4 fails on relative) for the duration."""
    before = os.environ.get("MINARI_DATASETS_PATH")
    os.environ["MINARI_DATASETS_PATH"] = str(root.resolve())
    try:
        yield
    finally:
        if before is None:
            del os.environ["MINARI_DATASETS_PATH"]
        else:
            os.environ["MINARI_DATASETS_PATH"] = before


def _buffer(index: int, rec: RecordedEpisode):
    from minari.data_collector import EpisodeBuffer

    ep, steps = rec.episode, rec.episode.steps
    ended = ep.outcome != "timeout"
    return EpisodeBuffer(
        id=index,
        seed=ep.seed,
        observations=ep.states,
        actions=ep.executed_actions.astype(np.float32 if ep.executed_actions.ndim == 2 else np.int64),
        rewards=ep.rewards.tolist(),
        terminations=[False] * (steps - 1) + [ended],
        truncations=[False] * (steps - 1) + [not ended],
        infos={
            "pilot_action": _with_reset(ep.pilot_actions),
            "copilot_action": _with_reset(ep.copilot_actions),
            "source": ["", *(SOURCES[s] for s in ep.sources)],
            **_q_values_info(ep.q_values),
            "outcome": [""] * steps + [ep.outcome],
            "wall_time": rec.wall_time.tolist(),
            "lsl_time": rec.lsl_time.tolist(),
        },
    )


def _q_values_info(q_values: np.ndarray) -> dict[str, np.ndarray]:
    """The `q_values` info (NaN at the reset); none for a copilot without Q-values (zero-width columns crash Arrow's writer)."""
    if not q_values.shape[1]:
        return {}
    return {"q_values": np.vstack([np.full((1, q_values.shape[1]), np.nan, np.float32), q_values])}


def _with_reset(actions: np.ndarray):
    """A proposal info's entries: the reset's (-1, or a NaN command) first, then each step's."""
    if actions.ndim == 1:
        return [RESET, *actions.tolist()]
    return np.vstack([np.full((1, actions.shape[1]), np.nan, np.float32), actions])


def _episode_metadata(ep: Episode) -> dict[str, Any]:
    return {
        "outcome": ep.outcome,
        "on_pad": ep.on_pad,
        "terrain": ep.terrain.tolist(),
        "pad_bounds": list(ep.pad_bounds),
        "params": ep.params,
    }


def _recorded(data: Mapping[str, Any], meta: Mapping[str, Any], task: Task) -> RecordedEpisode:
    """The episode of Minari's `data` (an episode's arrays) and its `meta`data."""
    infos = data["infos"]
    kind = np.float32 if task.continuous else np.int8
    steps = len(data["actions"])
    episode = Episode(
        seed=int(meta["seed"]),
        states=np.asarray(data["observations"], dtype=np.float32),
        pilot_actions=np.asarray(infos["pilot_action"][1:], dtype=kind),
        copilot_actions=np.asarray(infos["copilot_action"][1:], dtype=kind),
        executed_actions=np.asarray(data["actions"], dtype=kind),
        sources=np.array([SOURCES.index(s) for s in infos["source"][1:]], dtype=np.int8),
        rewards=np.asarray(data["rewards"], dtype=np.float64),
        q_values=np.asarray(infos["q_values"][1:], dtype=np.float32) if "q_values" in infos else np.zeros((steps, 0), np.float32),
        outcome=meta["outcome"],
        on_pad=bool(meta["on_pad"]),
        terrain=np.asarray(meta["terrain"]),
        pad_bounds=tuple(meta["pad_bounds"]),
        params=dict(meta["params"]),
        task=task.name,
    )
    return RecordedEpisode(episode, np.asarray(infos["wall_time"]), np.asarray(infos["lsl_time"]))
