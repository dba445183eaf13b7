"""The lander of each task, by name (`tasks.py`), and the settings an env config (`conf/env/<task>.yaml`) gives it."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from blendbench.envs.lunar_lander import PAD_CHUNKS, BlendLunarLander, pad_x_of_chunk
from blendbench.errors import BlendbenchError
from blendbench.settings import Setting, checked
from blendbench.tasks import Task, get_task

LANDER_KEYS = tuple(BlendLunarLander.SETTINGS)  # a lander's settings in an env config (conf/env/*.yaml)
ENV_KEYS = ("name", "id", "pilot_settings")  # an env config's other keys: the task, its gymnasium id, its pilots' defaults
PAD_GOALS = tuple((pad_x_of_chunk(k),) for k in PAD_CHUNKS)  # the pad tasks' candidate goals (`tasks.PAD`): the 9 pads' x


def make_lander(task: str | Task, render_mode: str | None = None, **settings) -> BlendLunarLander:
    """The task's lander with `settings` (any of `LANDER_KEYS`)."""
    task = get_task(task)
    return task.lander_class(render_mode=render_mode, continuous=task.continuous, **settings)


def lander_settings_of(task: Task) -> dict[str, Setting]:
    """The settings the task's lander takes from an env config (a continuous task has no `throttle`: its commands set the engines)."""
    cls = task.lander_class
    return {k: s for k, s in cls.SETTINGS.items() if not (task.continuous and k in cls.DISCRETE_SETTINGS)}


def checked_env(config: Mapping[str, Any]) -> dict[str, Any]:
    """An env config as the run flies and identifies it: its lander settings checked and normalised.

    One line, before anything is built, for a value of the wrong type or range, a key the task does not take,
    an `id` other than the task's gymnasium id, or `pilot_settings` that is not a mapping.
    """
    task = get_task(config.get("name", "lunarlander"))
    declared = lander_settings_of(task)
    unknown = [k for k in config if k not in ENV_KEYS and k not in declared]
    if unknown:
        raise BlendbenchError(f"env.{unknown[0]} is not a setting of env={task.name}: its settings are {', '.join(declared)}")
    if config.get("id", task.lander_id) != task.lander_id:
        raise BlendbenchError(f"env.id={config['id']} is not allowed: env={task.name} is {task.lander_id} (pick the task with env=<task>)")
    if not isinstance(config.get("pilot_settings", {}), Mapping):
        raise BlendbenchError(f"env.pilot_settings={config['pilot_settings']} is not allowed: it maps pilot settings to their defaults")
    return checked("env.", declared, config)


def lander_settings(config: Mapping[str, Any]) -> dict[str, Any]:
    """The checked lander settings of an env config, for `make_lander`."""
    return {k: v for k, v in checked_env(config).items() if k in LANDER_KEYS}
