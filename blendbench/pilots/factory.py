"""Build a pilot from its config: `{"name": <registered name>, **params}`, for a task."""

from __future__ import annotations

import inspect
from collections.abc import Mapping
from typing import Any

from blendbench.errors import BlendbenchError
from blendbench.pilots.base import Pilot, pilot_registry
from blendbench.settings import checked
from blendbench.tasks import Task, get_task


def make_pilot(config: Mapping[str, Any] | str, task: str | Task = "lunarlander") -> Pilot:
    """A pilot from a name or a config, flying `task`; a `base` entry (name or config) builds the pilot it corrupts, for the same task."""
    task = get_task(task)
    params = checked_pilot(config, task)
    cls = pilot_registry.get(params.pop("name"))
    if "base" in params:
        params["base"] = make_pilot(params["base"], task)
    try:
        pilot = cls(**params)
    except TypeError as err:
        raise _not_taken(cls, err) from None
    pilot.task = task
    pilot.check_task()
    return pilot


def checked_pilot(config: Mapping[str, Any] | str, task: str | Task = "lunarlander", prefix: str = "pilot.") -> dict[str, Any]:
    """The pilot config as the run flies and identifies it: its class's declared settings checked and normalised,
    its `base` (the pilot it corrupts) likewise, a base given as `{name: <pilot>}` alone as its name (the same pilot,
    one identity); one line for a bad one, before anything is built."""
    task = get_task(task)
    if not isinstance(config, (str, Mapping)):
        raise BlendbenchError(f"{prefix[:-1]}={config} is not allowed: a pilot is a name or a config {{name: ..., ...}}")
    params = {"name": config} if isinstance(config, str) else dict(config)
    if "name" not in params:
        raise BlendbenchError(f"a pilot config needs 'name': allowed are {', '.join(pilot_registry.names())}")
    cls = pilot_registry.get(params["name"])
    check_flies(cls, task)
    if "base" in params:
        base = checked_pilot(params["base"], task, f"{prefix}base.")
        params["base"] = base["name"] if set(base) == {"name"} else base
    try:
        inspect.signature(cls).bind(**{k: v for k, v in params.items() if k != "name"})  # a missing or unknown parameter
    except TypeError as err:
        raise _not_taken(cls, err) from None
    return checked(prefix, cls.settings, params)


def _not_taken(cls: type[Pilot], err: TypeError) -> BlendbenchError:
    return BlendbenchError(f"pilot '{cls.name}' does not take these parameters: {err}")


def check_flies(cls: type[Pilot], task: Task) -> None:
    """A one-line error unless pilot class `cls` flies `task`, naming the pilots that do."""
    if not cls.flies(task):
        raise BlendbenchError(f"pilot '{cls.name}' does not fly env={task.name}: the pilots that fly it are {', '.join(pilots_for(task))}")


def pilots_for(task: Task) -> list[str]:
    """The registered pilots whose class flies `task` (a pilot whose module does not import is left out)."""
    flying = []
    for name in pilot_registry.names():
        try:
            if pilot_registry.get(name).flies(task):
                flying.append(name)
        except (BlendbenchError, ImportError):
            continue
    return flying
