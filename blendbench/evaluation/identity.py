"""A condition's label and identity: every setting that can change its numbers, as a canonical text and a short hash.

The `condition` text (also the condition's label: two conditions never share it
unless they are one) lists, sorted by key, the env, pilot, copilot and
arbitrator names, the arbitrator's parameters, and every other setting whose
value differs from its default: the env's (`env.throttle=0.9`), the pilot's
(`pilot.lag_prob=0.85`, `pilot.base=...`), the copilot's training seed
(`copilot.seed=2`) or a checkpoint path of its own, `episodes`, `last_n` and the
bootstrap's resamples. An env's and a pilot's defaults are their config groups'
(`env=<env> pilot=<pilot>` as Hydra composes them with no other override), a
pilot's resolved against the run's env (a laggy pilot's `lag_prob` defaults to
the task's `env.pilot_settings.lag_prob`); the run's are conf/config.yaml's.
An arbitrator is named as `checked_arbitrator` names it, so a class has one
identity however it is loaded (by name or by `_target_`).

`condition_id` hashes that text with the run's `seed` and the copilot checkpoint's
content hash (`copilot_sha`), so a copilot retrained in place is a new condition.
Two results share a `condition_id` only if every one of these is the same; the
leaderboard keys its rows on it. Pooling over seeds groups on (`condition`, `copilot_sha`).
"""

from __future__ import annotations

import functools
import hashlib
import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from blendbench.provenance import file_sha256

if TYPE_CHECKING:
    from blendbench.evaluation.condition import Condition

RUN_DEFAULTS = {"episodes": 100, "last_n": None, "bootstrap": 10_000}  # conf/config.yaml's
NOT_SETTINGS = ("name", "id", "_target_")  # a config's name is its own key; the env's gymnasium id follows from its name


@dataclass(frozen=True)
class ConditionIdentity:
    condition: str  # the canonical text (the seed excluded: it has its own column); the condition's label
    condition_id: str  # 12 hex digits of the hash of condition, seed and copilot_sha
    copilot_seed: int | None  # the copilot's training seed, from its metadata (None: unknown)
    copilot_sha: str  # 12 hex digits of the checkpoint's SHA-256 ('' without a checkpoint file)

    def shared(self) -> str:
        """The condition's text without the arbitrator's settings: what every condition of one run has in common."""
        return " ".join(t for t in self.condition.split(" ") if not t.startswith("arbitrator"))


@dataclass(frozen=True)
class CopilotProvenance:
    """Which copilot flew: its name, training seed (its metadata's), checkpoint hash, and a checkpoint path of its own."""

    name: str
    seed: int | None = None
    sha: str = ""  # '' without a checkpoint file
    checkpoint: str | None = None  # None: a shipped checkpoint (or none)

    @classmethod
    def of(cls, copilot) -> CopilotProvenance:
        """The provenance of a loaded copilot (`checkpoint` and `metadata` where it has them)."""
        from blendbench.copilots.common.checkpoints import ASSETS

        path = getattr(copilot, "checkpoint", None)
        seed = getattr(copilot, "metadata", {}).get("seed")
        name = getattr(copilot, "name", "copilot")
        if path is None:
            return cls(name, seed)
        return cls(name, seed, file_sha256(path), None if Path(path).resolve().parent == ASSETS else str(path))


def canonical(value: Any) -> str:
    """A value as the identity writes it: 0.85, 1, true, null, text; nested configs as {k=v,...} sorted."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return "nan" if math.isnan(value) else (str(int(value)) if value.is_integer() else f"{value:.12g}")
    if isinstance(value, Mapping):
        return "{" + ",".join(f"{k}={canonical(v)}" for k, v in sorted(value.items())) + "}"
    if isinstance(value, (list, tuple)):
        return "[" + ",".join(canonical(v) for v in value) + "]"
    return str(value).replace(" ", "_")


@functools.cache
def _group_configs(env: str, pilot: str) -> tuple[dict[str, Any], dict[str, Any]]:
    """The env's config (resolved) and the pilot's (its interpolations unresolved) that Hydra composes for
    `env=<env> pilot=<pilot>` alone; {} for a group option Hydra does not know (a pilot given in Python only)."""
    from hydra import compose, initialize_config_module
    from hydra.core.global_hydra import GlobalHydra
    from hydra.errors import HydraException
    from omegaconf import OmegaConf

    def composed(*overrides: str):
        try:
            return compose("config", list(overrides))
        except HydraException:
            return None

    def both() -> tuple[dict[str, Any], dict[str, Any]]:
        cfg = composed(f"env={env}", f"pilot={pilot}")
        env_cfg, pilot_cfg = (cfg, cfg) if cfg is not None else (composed(f"env={env}"), composed(f"pilot={pilot}"))
        return ({} if env_cfg is None else OmegaConf.to_container(env_cfg.env, resolve=True),
                {} if pilot_cfg is None else OmegaConf.to_container(pilot_cfg.pilot, resolve=False))

    if GlobalHydra.instance().is_initialized():  # inside a Hydra job: its own search path
        return both()
    with initialize_config_module("blendbench.conf", version_base="1.3"):
        return both()


def group_defaults(env: Mapping[str, Any], pilot: str) -> tuple[dict[str, Any], dict[str, Any]]:
    """The defaults of `env`'s settings and of pilot `pilot`'s: their config groups' (`_group_configs`), the pilot's
    resolved against `env` over its group's (a setting that does not resolve there has no fixed default and is left out)."""
    from omegaconf import OmegaConf
    from omegaconf.errors import OmegaConfBaseException

    env_defaults, written = _group_configs(str(env["name"]), pilot)
    root = OmegaConf.create({"env": {**env_defaults, **env}, "pilot": written})
    pilot_defaults = {}
    for key in written:
        try:
            value = OmegaConf.select(root, f"pilot.{key}", throw_on_resolution_failure=True)
        except OmegaConfBaseException:
            continue
        pilot_defaults[key] = OmegaConf.to_container(value, resolve=True) if OmegaConf.is_config(value) else value
    return env_defaults, pilot_defaults


def _differing(prefix: str, settings: Mapping[str, Any], defaults: Mapping[str, Any]) -> dict[str, str]:
    """`prefix.key=value` for each setting not at its default (a nested config counts as one value)."""
    out = {}
    for key, value in settings.items():
        if key in NOT_SETTINGS or (key in defaults and canonical(defaults[key]) == canonical(value)):
            continue
        out[f"{prefix}.{key}"] = canonical(value)
    return out


def identify(condition: Condition, copilot: CopilotProvenance) -> ConditionIdentity:
    """The label and identity of `condition` flown by `copilot`."""
    env, pilot, arbitrator = condition.env, condition.pilot, condition.arbitrator
    env_defaults, pilot_defaults = group_defaults(env, str(pilot["name"]))
    terms = {"env": env["name"], "pilot": canonical(pilot["name"]), "copilot": copilot.name, "arbitrator": arbitrator["name"]}
    terms |= _differing("env", env, env_defaults)
    terms |= _differing("pilot", pilot, pilot_defaults)
    terms |= {f"arbitrator.{k}": canonical(v) for k, v in arbitrator.items() if k not in NOT_SETTINGS}
    if copilot.seed:
        terms["copilot.seed"] = str(copilot.seed)
    if copilot.checkpoint:
        terms["copilot.checkpoint"] = canonical(copilot.checkpoint)
    for key, value in {"episodes": condition.episodes, "last_n": condition.last_n, "bootstrap": condition.bootstrap}.items():
        if canonical(value) != canonical(RUN_DEFAULTS[key]):
            terms[key] = canonical(value)
    text = " ".join(f"{k}={v}" for k, v in sorted(terms.items()))
    digest = hashlib.sha256(f"{text} seed={condition.seed} copilot.sha256={copilot.sha}".encode()).hexdigest()[:12]
    return ConditionIdentity(text, digest, copilot.seed, copilot.sha)
