"""The arbitrator registry and the factory that builds one from its config."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from blendbench.arbitrators.base import Arbitrator
from blendbench.errors import BlendbenchError
from blendbench.registry import Registry
from blendbench.settings import checked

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
    `module.Class` (`arbitrator_registry.name_of`). The class's declared
    `settings` are checked before it is built.
    """
    if isinstance(config, str):
        config = {"name": config}
    params = dict(config)
    if "_target_" in params:
        cls = _target_class(params.pop("_target_"))
        name = params.pop("name", None)
    elif "name" in params:
        cls, name = arbitrator_registry.get(params.pop("name")), None
    else:
        raise BlendbenchError("an arbitrator config needs 'name' (a registered arbitrator) or '_target_' (a class)")
    arbitrator = _built(cls, checked("arbitrator.", cls.settings, params))
    if "_target_" in config:
        arbitrator.name = str(name) if name else arbitrator_registry.name_of(cls)
    return arbitrator


def _target_class(target: Any) -> type[Arbitrator]:
    """The class a `_target_` names, imported but not called: a one-line error unless it is an Arbitrator subclass.

    (Hydra's `instantiate` would call whatever it names, `numpy.save` or `pathlib.Path.touch` included, before the
    result could be refused.)
    """
    from hydra._internal.utils import _locate  # what `instantiate` looks a target up with (its public `get_object` logs the failure too)

    try:
        found = _locate(str(target))
    except Exception as err:  # an import error, a missing attribute: whatever the named module raises
        raise BlendbenchError(f"arbitrator _target_={target} cannot be found: {' '.join(str(err).split()) or type(err).__name__}") from None
    if not (isinstance(found, type) and issubclass(found, Arbitrator)):
        raise BlendbenchError(f"arbitrator _target_={target} is not an Arbitrator: it must name a subclass of blendbench.arbitrators.Arbitrator")
    return found


def _built(cls: type[Arbitrator], params: dict[str, Any]) -> Arbitrator:
    """`cls(**params)`, its refusal of a parameter as one line."""
    try:
        return cls(**params)
    except TypeError as err:
        raise BlendbenchError(f"arbitrator '{cls.name}' does not take these parameters: {err}") from None
    except ValueError as err:  # a plugin's own check of its parameters
        raise BlendbenchError(f"arbitrator '{cls.name}' refused {params}: {str(err).splitlines()[0] if str(err) else 'ValueError'}") from None
