"""The arbitrator registry and the factory that builds one from its config."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from blendbench.arbitrators.base import Arbitrator
from blendbench.errors import BlendbenchError
from blendbench.registry import Registry

# built-in arbitrators that live above this package (they load a network), imported when first named
ABOVE = {"ida": "blendbench.experts.ida:InterventionalAssistance"}
arbitrator_registry: Registry[Arbitrator] = Registry("arbitrator", "blendbench.arbitrators", ABOVE)
register_arbitrator = arbitrator_registry.register


def make_arbitrator(config: Mapping[str, Any] | str) -> Arbitrator:
    """Build an arbitrator from a name or a config, named the same however it was loaded.

    A config is either `{"name": <registered name>, **params}` or a Hydra-style
    `{"_target_": "package.module.Class", **params}` naming any Arbitrator subclass.
    A `_target_` one is named by the config's `name` if it has one, else by the
    name its class is registered under (an entry point's, a built-in's), else
    `module.Class` (`arbitrator_registry.name_of`).
    """
    if isinstance(config, str):
        config = {"name": config}
    params = dict(config)
    if "_target_" in params:
        from hydra.errors import InstantiationException
        from hydra.utils import instantiate

        target = params["_target_"]
        name = params.pop("name", None)
        try:
            arbitrator = instantiate(params, _convert_="all")
        except InstantiationException as err:
            raise BlendbenchError(f"arbitrator _target_={target!r} could not be built: {err}".splitlines()[0]) from None
        if isinstance(arbitrator, Arbitrator):
            arbitrator.name = str(name) if name else arbitrator_registry.name_of(type(arbitrator))
    else:
        if "name" not in params:
            raise BlendbenchError("an arbitrator config needs 'name' (a registered arbitrator) or '_target_' (a class)")
        cls = arbitrator_registry.get(params.pop("name"))
        try:
            arbitrator = cls(**params)
        except TypeError as err:
            raise BlendbenchError(f"arbitrator '{cls.name}' does not take these parameters: {err}") from None
        except ValueError as err:  # a plugin's own check of its parameters
            raise BlendbenchError(f"arbitrator '{cls.name}' refused {params}: {str(err).splitlines()[0] if str(err) else 'ValueError'}") from None
    if not isinstance(arbitrator, Arbitrator):
        raise BlendbenchError(f"{arbitrator!r} is not an Arbitrator: subclass blendbench.arbitrators.Arbitrator")
    return arbitrator
