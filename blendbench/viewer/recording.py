"""The recording of one run, as the `logger` config group asks (conf/logger/).

`logger=none` records nothing. `logger=rerun` records every episode, with the default
blueprint, to one of three sinks:

| `logger.sink` | where it goes |
|---|---|
| `file` (default) | `logger.path`: by default `episodes.rrd` in the run's output dir, which Hydra makes per multirun job |
| `spawn` | a Rerun viewer started for the run |
| `connect` | the Rerun viewer already running at `logger.url` |

A file is written beside its path (`<path>.<host>-<pid>.part`) and moved there when the
run ends, so a failed run leaves no half-written recording behind; the `.part` of a run
that was killed outright is removed by the next run that records beside it
(`blendbench.files`).
"""

from __future__ import annotations

import os
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Any

from omegaconf import DictConfig, OmegaConf

from blendbench.errors import BlendbenchError
from blendbench.files import part_path, remove_dead_parts
from blendbench.viewer.files import viewer_executable

if TYPE_CHECKING:
    import rerun as rr
    import rerun.blueprint as rrb

    from blendbench.viewer.recorder import RerunRecorder

SINKS = ("file", "spawn", "connect")


@contextmanager
def recording(cfg: DictConfig, conditions: Sequence[Mapping[str, Any]], launch_dir: str | Path = ".") -> Iterator[RerunRecorder | None]:
    """The run's recorder, its config already logged; None with `logger=none`.

    `conditions` are the run's arbitrator configs; a relative `logger.path` is taken from `launch_dir`.
    """
    logger = cfg.logger
    if logger.name == "none":
        yield None
        return
    if logger.sink not in SINKS:
        raise BlendbenchError(f"logger.sink={logger.sink!r} is not allowed: choose {', '.join(SINKS)}")
    path = Path(launch_dir, logger.path) if logger.sink == "file" else None
    recorder, part = _start(cfg, conditions, path)
    completed = False
    try:
        yield recorder
        completed = True
    finally:
        recorder.close()
        if part and completed:
            os.replace(part, path)
        elif part:
            part.unlink(missing_ok=True)


def _start(cfg: DictConfig, conditions: Sequence[Mapping[str, Any]], path: Path | None) -> tuple[RerunRecorder, Path | None]:
    """A recorder on a stream with the default blueprint and the config; the file being written, if any."""
    import rerun as rr  # loaded only when something is recorded: it takes a while

    from blendbench.viewer.blueprint import default_blueprint
    from blendbench.viewer.paths import APP_ID, condition_key, episode_timelines
    from blendbench.viewer.recorder import RerunRecorder

    keys = [condition_key(c) for c in conditions]
    task = OmegaConf.select(cfg, "env.name", default="lunarlander")
    blueprint = default_blueprint(keys, episode_timelines(cfg.seed, cfg.episodes), task)
    stream = rr.RecordingStream(APP_ID)
    if path:
        part = _save_to_part(stream, path, blueprint)
    else:
        part = None
        _stream_to_viewer(stream, cfg.logger, blueprint)
    stream.send_recording_name(f"{cfg.pilot.name} pilot, seed {cfg.seed}: {', '.join(keys)}")
    recorder = RerunRecorder(stream, conditions, target=str(path) if path else f"the viewer ({cfg.logger.sink})", task=task)
    recorder.log_config(f"```yaml\n{OmegaConf.to_yaml(cfg, resolve=True)}```\n")
    return recorder, part


def _save_to_part(stream: rr.RecordingStream, path: Path, blueprint: rrb.Blueprint) -> Path:
    """Write `stream` to `<path>.part`, which `recording` moves to `path` at the end."""
    if path.is_dir():
        raise BlendbenchError(f"logger.path={path} is a folder: give the path of the .rrd file to write")
    part = part_path(path)
    remove_dead_parts(path.parent)
    try:
        part.parent.mkdir(parents=True, exist_ok=True)
        stream.save(part, default_blueprint=blueprint)
    except (OSError, RuntimeError) as err:
        raise BlendbenchError(f"logger.path={path} cannot be written: {str(err).splitlines()[0]}") from None
    return part


def _stream_to_viewer(stream: rr.RecordingStream, logger: DictConfig, blueprint: rrb.Blueprint) -> None:
    """Send `stream` to a viewer started for it (`spawn`) or running at `logger.url` (`connect`)."""
    try:
        if logger.sink == "spawn":
            stream.spawn(executable_path=viewer_executable(), default_blueprint=blueprint)
        else:
            stream.connect_grpc(logger.url, default_blueprint=blueprint)
    except (RuntimeError, ValueError) as err:
        raise BlendbenchError(f"logger.sink={logger.sink} failed: {str(err).splitlines()[0]}") from None
