"""Refusing a condition setting (β, α) that the command line sets but no condition of the run uses.

`conf/config.yaml` holds `beta` and `alpha` at the top level so that
`blendbench +arbitrator=abeta beta=0.7` reads well; an arbitrator's YAML takes
them in by interpolation (`beta: ${beta}`). Without such an arbitrator the value
would be dropped without a word (`blendbench beta=0.5` runs the default
comparison, whose Aβ levels are fixed), so a knob given on the command line must
reach at least one condition of the run (of one job of a sweep).
"""

from __future__ import annotations

import functools
import re
from collections.abc import Iterable, Mapping, Sequence
from importlib.resources import files
from typing import Any

from omegaconf import DictConfig, OmegaConf

from blendbench.errors import BlendbenchError


@functools.cache
def knob_users() -> dict[str, tuple[str, ...]]:
    """Top-level knob -> the shipped arbitrator configs that interpolate it: {'beta': ('abeta',), 'alpha': ('qblend',)}."""
    users: dict[str, list[str]] = {}
    for yaml in sorted(files("blendbench.conf").joinpath("arbitrator").iterdir(), key=lambda p: p.name):
        if yaml.name.endswith(".yaml"):
            for knob in re.findall(r"\$\{(\w+)\}", yaml.read_text()):
                users.setdefault(knob, []).append(yaml.name.removesuffix(".yaml"))
    return {k: tuple(v) for k, v in users.items()}


def uses(cfg: DictConfig, knob: str) -> bool:
    """Whether a condition of `cfg` (its `+arbitrator`, else its comparison) takes `knob` in by interpolation."""
    node = cfg.arbitrator if "arbitrator" in cfg else cfg.comparison.conditions
    return f"${{{knob}}}" in repr(OmegaConf.to_container(node, resolve=False))


def given_knobs(overrides: Iterable[str]) -> dict[str, str]:
    """The knobs set on the command line (`beta=0.5`, `beta=0.1,0.9`): knob -> the override as typed."""
    given = {}
    for override in overrides:
        key = override.split("=", 1)[0].lstrip("+~")
        if key in knob_users() and "=" in override:
            given[key] = override.lstrip("+~")
    return given


def check_knobs_used(jobs: Sequence[DictConfig], overrides: Iterable[str]) -> None:
    """Refuse a knob of `overrides` that no job's conditions use, with the arbitrator that would use it."""
    for knob, typed in given_knobs(overrides).items():
        if any(uses(cfg, knob) for cfg in jobs):
            continue
        hint = " or ".join(f"+arbitrator={name}" for name in knob_users()[knob])
        chosen = _chosen_arbitrators(jobs)
        if chosen:
            raise BlendbenchError(f"{typed} is set but +arbitrator={chosen} does not use it: {knob} is for {hint}")
        raise BlendbenchError(f"{typed} is set but no condition uses it: add {hint}")


def _chosen_arbitrators(jobs: Sequence[DictConfig]) -> str:
    """The `+arbitrator` names of the jobs (comma-separated, as a sweep is typed); '' for the comparison."""
    names = []
    for cfg in jobs:
        if "arbitrator" in cfg:
            name = _name(cfg.arbitrator)
            if name not in names:
                names.append(name)
    return ",".join(names)


def _name(arbitrator: Mapping[str, Any]) -> str:
    return str(arbitrator.get("name") or arbitrator.get("_target_") or "?")

