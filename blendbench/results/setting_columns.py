"""Every setting of a condition as a column of its own: `env.throttle`, `pilot.lag_prob`, `arbitrator.beta`, `copilot.seed`.

A record's `condition` text names only the settings that differ from their
defaults; these columns hold the value flown of every one, default or not, so
`records["pilot.lag_prob"] == 0.85` selects what `pilot == "laggy"` cannot. A
nested setting is flattened with dots (`pilot.base.noise_prob`); a list is
written as the identity writes it (`[0,1]`). Records written before these columns
existed get them from their `condition` text (`condition_of_text`), with each
setting the text leaves out at its default, as the run that flew them had it.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Mapping
from typing import Any

import yaml

from blendbench.evaluation.condition import Condition
from blendbench.evaluation.identity import NOT_SETTINGS, RUN_DEFAULTS, CopilotProvenance, canonical, group_defaults

SECTIONS = ("env", "pilot", "arbitrator", "copilot")  # a setting column's prefix


def setting_columns(condition: Condition, copilot: CopilotProvenance) -> dict[str, Any]:
    """The setting columns of `condition` flown by `copilot`, sorted: booleans, numbers and texts as they are."""
    columns = {}
    for section, settings in (("env", condition.env), ("pilot", condition.pilot), ("arbitrator", condition.arbitrator)):
        columns |= _flattened(section, {k: v for k, v in settings.items() if k not in NOT_SETTINGS})  # names have columns of their own
    columns |= {"copilot.seed": copilot.seed, "copilot.checkpoint": copilot.checkpoint}
    return dict(sorted(columns.items()))


def _flattened(prefix: str, settings: Mapping[str, Any]) -> dict[str, Any]:
    out = {}
    for key, value in settings.items():
        if isinstance(value, Mapping):
            out |= _flattened(f"{prefix}.{key}", value)
        else:
            out[f"{prefix}.{key}"] = canonical(value) if isinstance(value, (list, tuple)) else value
    return out


@functools.cache
def condition_of_text(text: str) -> tuple[Condition, str | None]:
    """The condition a `condition` text names (every setting it leaves out at its default), and its copilot checkpoint
    of its own (None: the shipped one)."""
    terms = dict(term.split("=", 1) for term in text.split(" "))

    def section(prefix: str) -> dict[str, Any]:
        return {k[len(prefix) + 1:]: _value(v) for k, v in terms.items() if k.startswith(f"{prefix}.")}

    env = {"name": terms["env"], **section("env")}
    env_defaults, pilot_defaults = group_defaults(env, terms["pilot"])
    pilot = {**pilot_defaults, "name": terms["pilot"], **section("pilot")}
    run = {key: _value(terms[key]) if key in terms else default for key, default in RUN_DEFAULTS.items()}
    condition = Condition({**env_defaults, **env}, pilot, {"name": terms["arbitrator"], **section("arbitrator")}, **run)
    return condition, terms.get("copilot.checkpoint")


def _value(text: str) -> Any:
    """A value as `identity.canonical` wrote it, read back: 0.85, 1e-05, 1, true, null, text, [0,1], {k=v,...}."""
    value = yaml.safe_load(re.sub(r"(?<=[{,])([^{},=]+)=", r"\1: ", text))
    if isinstance(value, str):
        try:
            return float(value)  # YAML reads 1e-05 as a text
        except ValueError:
            pass
    return value
