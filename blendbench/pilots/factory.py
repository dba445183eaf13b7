"""Build a pilot from its config: `{"name": <registered name>, **params}`, for a task."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from blendbench.errors import BlendbenchError
from blendbench.pilots.base import Pilot, pilot_registry
from blendbench.tasks import Task, get_task


def make_pilot(config: Mapping[str, Any] | str, task: str | Task = "lunarlander") -> Pilot:
    """A pilot from a name or a config, flying `task`; a `base` entry (name or config) builds the pilot it corrupts, for the same task."""
    task = get_task(task)
    params = {"name": config} if isinstance(config, str) else dict(config)
    if "name" not in params:
        raise BlendbenchError(f"a pilot config needs 'name': allowed are {', '.join(pilot_registry.names())}")
    cls = pilot_registry.get(params.pop("name"))
    check_flies(cls, task)
    if "base" in params:
        params["base"] = make_pilot(params["base"], task)
    try:
        pilot = cls(**params)
    except TypeError as err:
        raise BlendbenchError(f"pilot '{cls.name}' does not take these parameters: {err}") from None
    pilot.task = task
    pilot.check_task()
    return pilot


def check_flies(cls: type[Pilot], task: Task) -> None:
    """A one-line error unless pilot class `cls` flies `task`, naming the pilots that do."""
    if task.name not in cls.tasks:
        raise BlendbenchError(f"pilot '{cls.name}' does not fly env={task.name}: the pilots that fly it are {', '.join(pilots_for(task))}")


def pilots_for(task: Task) -> list[str]:
    """The registered pilots whose class flies `task` (a pilot whose module does not import is left out)."""
    flying = []
    for name in pilot_registry.names():
        try:
            if task.name in pilot_registry.get(name).tasks:
                flying.append(name)
        except (BlendbenchError, ImportError):
            continue
    return flying
