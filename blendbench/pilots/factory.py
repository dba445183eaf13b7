"""Build a pilot from its config: `{"name": <registered name>, **params}`."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from blendbench.errors import BlendbenchError
from blendbench.pilots.base import Pilot, pilot_registry


def make_pilot(config: Mapping[str, Any] | str) -> Pilot:
    """A pilot from a name or a config; a `base` entry (name or config) builds the pilot it corrupts."""
    params = {"name": config} if isinstance(config, str) else dict(config)
    if "name" not in params:
        raise BlendbenchError(f"a pilot config needs 'name': allowed are {', '.join(pilot_registry.names())}")
    cls = pilot_registry.get(params.pop("name"))
    if "base" in params:
        params["base"] = make_pilot(params["base"])
    try:
        return cls(**params)
    except TypeError as err:
        raise BlendbenchError(f"pilot '{cls.name}' does not take these parameters: {err}") from None
