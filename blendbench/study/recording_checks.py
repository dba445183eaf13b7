"""Checks of a trial's recording as it is read back: a damaged or foreign file is one line that names it.

A recording (`recording.py`) is Minari's arrow layout: `data/metadata.json`
(the dataset: `total_episodes`, the spaces, `blendbench`'s record), then per
episode `data/<i>/metadata.json` and `data/<i>/part-0.arrow`. Minari itself
reads a missing arrow file as no episode and a truncated one as a traceback;
these checks say which file is wrong and how, before or while it is read.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from blendbench.errors import BlendbenchError
from blendbench.study.files import read_json
from blendbench.tasks import Task

DATA_FORMAT = "arrow"  # what write_dataset writes
RECORDING_SOURCES = ("human", "simulated")  # who flew it (session.recording_source)
RECORD_KEYS = ("participant", "position", "trial")
TRIAL_KEYS = ("name", "arbitrator", "seed", "index", "human")
EPISODE_KEYS = ("seed", "outcome", "on_pad", "terrain", "pad_bounds", "params")
INFO_KEYS = ("pilot_action", "copilot_action", "source", "outcome", "wall_time", "lsl_time")
MOVE_AWAY = "the trial's recording is damaged: restore it from a backup, or move its folder away to fly the trial again"


def checked_metadata(data: Path) -> dict[str, Any]:
    """`data/metadata.json`, checked to be a blendbench trial's: arrow, its episode count matching its folders, a record."""
    path = data / "metadata.json"
    metadata = read_json(path, "trial recording metadata")
    if not isinstance(metadata, dict):
        _refuse(path, f"it holds a JSON {type(metadata).__name__}, not an object")
    if "blendbench" not in metadata:
        raise BlendbenchError(f"{data.parent} is a Minari dataset, but not a blendbench trial recording (no 'blendbench' metadata)")
    if metadata.get("source") not in RECORDING_SOURCES:
        _refuse(path, f"source={metadata.get('source')!r}: a recording's source is {' or '.join(RECORDING_SOURCES)}")
    if metadata.get("data_format") != DATA_FORMAT:
        _refuse(path, f"data_format={metadata.get('data_format')!r}: blendbench recordings are {DATA_FORMAT!r}")
    _check_episode_folders(data, metadata.get("total_episodes"))
    _check_record(path, metadata["blendbench"])
    return metadata


def check_spaces(path: Path, metadata: Mapping[str, Any], task: Task) -> None:
    """The dataset's observation and action spaces are gymnasium spaces of the shapes `task` flies."""
    from minari.serialization import deserialize_space

    wanted = {"observation_space": (task.obs_size,), "action_space": (2,) if task.continuous else ()}
    for key, shape in wanted.items():
        try:
            space = deserialize_space(metadata.get(key))
        except (ValueError, KeyError, TypeError, AttributeError, NotImplementedError) as err:
            _refuse(path, f"its {key} is not a gymnasium space ({type(err).__name__}: {err})")
        if space.shape != shape:
            _refuse(path, f"its {key} has the shape {space.shape}: env {task.name} has {shape}")


def episode_metadata(data: Path, index: int) -> dict[str, Any]:
    """Episode `index`'s `metadata.json`, checked to hold what `write_dataset` puts there, and its arrow file to exist."""
    folder = data / str(index)
    if not any(folder.glob("*.arrow")):
        _refuse(folder / "part-0.arrow", f"missing: episode {index}'s steps are not there")
    path = folder / "metadata.json"
    meta = read_json(path, f"episode {index}'s metadata")
    missing = [key for key in EPISODE_KEYS if key not in meta] if isinstance(meta, dict) else list(EPISODE_KEYS)
    if missing:
        _refuse(path, f"it lacks {', '.join(missing)}")
    return meta


def arrow_episode(storage, data: Path, index: int) -> dict[str, Any]:
    """Episode `index` as Minari reads it, from `data/<index>/*.arrow`; a damaged file is one line that names it."""
    import pyarrow

    arrow = next(iter((data / str(index)).glob("*.arrow")))
    try:
        episode = next(iter(storage.get_episodes([index])))
    except (pyarrow.ArrowException, OSError, StopIteration) as err:
        _refuse(arrow, f"truncated or not an Arrow file ({_reason(err)})")
    except ValueError as err:
        _refuse(arrow, f"its steps do not fit the spaces in metadata.json ({_reason(err)})")
    missing = [key for key in INFO_KEYS if key not in episode["infos"]]
    if missing:
        _refuse(data / str(index), f"its steps lack the infos {', '.join(missing)}")
    return episode


def _check_episode_folders(data: Path, total) -> None:
    """`data` holds the folders 0 .. total-1, and no others."""
    if type(total) is not int or total < 1:
        _refuse(data / "metadata.json", f"total_episodes={total!r}: a trial holds a whole number >= 1 of episodes")
    folders = {p.name for p in data.iterdir() if p.is_dir() and p.name.isdigit()}
    missing = [i for i in range(total) if str(i) not in folders]
    if missing:
        _refuse(data / str(missing[0]), f"missing: metadata.json says total_episodes={total}, and {len(folders)} episode folders are there")
    if len(folders) != total:
        _refuse(data / "metadata.json", f"total_episodes={total}, but {len(folders)} episode folders are there")


def _check_record(path: Path, record) -> None:
    """The `blendbench` record: an object with the trial as the plan had it."""
    trial = record.get("trial") if isinstance(record, dict) else None
    if not isinstance(trial, dict) or any(key not in record for key in RECORD_KEYS) or not isinstance(record.get("env", {}), dict):
        _refuse(path, f"its 'blendbench' record is not an object with {', '.join(RECORD_KEYS)} (and an env object)")
    missing = [key for key in TRIAL_KEYS if key not in trial]
    if missing:
        _refuse(path, f"its trial lacks {', '.join(missing)}")


def _refuse(path: Path, problem: str):
    raise BlendbenchError(f"{path}: {problem}; {MOVE_AWAY}")


def _reason(err: BaseException) -> str:
    """The first line of an error, without pyarrow's prefix naming the file again."""
    text = str(err).splitlines()[0] if str(err) else type(err).__name__
    return text.rsplit("': ", 1)[-1]

