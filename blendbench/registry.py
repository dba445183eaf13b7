"""Name -> class registries for arbitrators and pilots (BenchMARL's pattern, plus entry points).

Built-ins register with the decorator when their module is imported. Classes from
other packages join through a Python entry point in the registry's group, e.g. in
the other package's `pyproject.toml`:

    [project.entry-points."blendbench.arbitrators"]
    mine = "my_package.my_module:MyArbitrator"
"""

from __future__ import annotations

import importlib
from importlib.metadata import entry_points
from collections.abc import Mapping
from typing import Callable, ClassVar, Generic, TypeVar

import numpy as np

from blendbench.errors import BlendbenchError
from blendbench.settings import Setting

T = TypeVar("T")
UNIFORM_BLOCK = 256  # values `Registered.uniform` draws at once


class Registered:
    """What a registry holds (arbitrators, pilots): a class-level `name`, and a random stream.

    `name` is the registered name; a class that is not registered goes by
    `module.Class` (so two classes of one name never share a leaderboard row). Randomised behaviour draws only from `self.rng`, which `reset` seeds.
    `settings` declares the type and range of the constructor's parameters (`settings.py`): the factories check a
    config's values against it before the class is built, so a bad one is refused before any work.
    """

    name: ClassVar[str] = ""
    settings: ClassVar[Mapping[str, Setting]] = {}

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        if "name" not in cls.__dict__:
            cls.name = f"{cls.__module__}.{cls.__qualname__}"

    _uniforms_of = None  # the generator `uniform`'s block came from (it starts over when `self.rng` is replaced)
    _uniforms: list[float] | tuple = ()  # the block; empty until the first draw
    _next = 0  # the block's next value

    def __init__(self) -> None:
        self.rng = np.random.default_rng()

    def uniform(self) -> float:
        """The value `self.rng.random()` would give next, drawn in blocks of UNIFORM_BLOCK (one numpy call, not one a value:
        numpy's `random(n)` draws the same doubles as n calls).

        The generator runs up to a block ahead of the values taken: a rule that draws with `uniform` draws nothing
        else from `self.rng` after it (the next `start_episode` reseeds both).
        """
        i = self._next
        if i == len(self._uniforms) or self._uniforms_of is not self.rng:
            self._uniforms_of, self._uniforms, i = self.rng, self.rng.random(UNIFORM_BLOCK).tolist(), 0
        self._next = i + 1
        return self._uniforms[i]

    def setting(self, key: str, value):
        """`value` checked and normalised by its declared setting (`settings`), for a constructor called directly."""
        return self.settings[key].check(key, value)

    def reset(self, seed: int | np.random.SeedSequence | None = None) -> None:
        """Start an episode; `seed` fixes every random choice made until the next reset.

        A hook that subclasses may extend; the runs call `start_episode`, which seeds
        `self.rng` itself first, so an override that skips `super().reset` still flies seeded.
        """
        self.rng = np.random.default_rng(seed)

    def start_episode(self, seed: int | np.random.SeedSequence | None) -> None:
        """Seed `self.rng` with `seed`, then call the `reset(seed)` hook."""
        self.rng = np.random.default_rng(seed)
        self.reset(seed)


class Registry(Generic[T]):
    """Classes of one kind (`arbitrator`, `pilot`), by name."""

    def __init__(self, kind: str, entry_point_group: str, above: dict[str, str] | None = None):
        """`above`: built-ins by name whose modules sit above the registry's package ("module:Class"), imported when first named."""
        self.kind = kind
        self.entry_point_group = entry_point_group
        self._classes: dict[str, type[T]] = {}
        self._above = dict(above or {})
        self._entry_points_loaded = False

    def register(self, name: str) -> Callable[[type[T]], type[T]]:
        def add(cls: type[T]) -> type[T]:
            if name in self._classes and self._classes[name] is not cls:
                raise BlendbenchError(f"{self.kind} name '{name}' is taken by {self._classes[name].__qualname__}")
            self._classes[name] = cls
            cls.name = name
            return cls

        return add

    def _load_entry_points(self) -> None:
        if self._entry_points_loaded:
            return
        self._entry_points_loaded = True
        for ep in entry_points(group=self.entry_point_group):
            if ep.name not in self._classes:
                self.register(ep.name)(ep.load())

    def external_names(self) -> list[str]:
        """Names offered by other packages' entry points (without importing them)."""
        return sorted(ep.name for ep in entry_points(group=self.entry_point_group))

    def name_of(self, cls: type) -> str:
        """The name `cls` goes by: the one it is registered under (built-in or entry point), else `module.Class`.

        Entry points are matched by the `module:Class` they name, without loading any.
        """
        for name, registered in self._classes.items():
            if registered is cls:
                return name
        spelled = f"{cls.__module__}:{cls.__qualname__}"
        for ep in entry_points(group=self.entry_point_group):
            if ep.value.replace(" ", "") == spelled:
                return ep.name
        return f"{cls.__module__}.{cls.__qualname__}"

    def names(self) -> list[str]:
        self._load_entry_points()
        return sorted({*self._classes, *self._above})

    def get(self, name: str) -> type[T]:
        if name not in self._classes and name in self._above:
            module, attr = self._above[name].split(":")
            getattr(importlib.import_module(module), attr)  # registers itself on import
        if name not in self._classes:
            self._load_entry_points()
        if name not in self._classes:
            raise BlendbenchError(f"unknown {self.kind} '{name}': allowed are {', '.join(self.names())}")
        return self._classes[name]
