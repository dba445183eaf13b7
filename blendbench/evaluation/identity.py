"""A condition's identity: every setting that can change its numbers, as a canonical text and a short hash.

The `condition` text lists, sorted by key, the env, pilot, copilot and arbitrator
names, the arbitrator's parameters, and every other setting whose value differs
from its default: the env's (`env.throttle=0.9`), the pilot's (`pilot.lag_prob=0.85`,
`pilot.base=...`), the copilot's training seed (`copilot.seed=2`) or a checkpoint
path of its own, `episodes`, `last_n` and the bootstrap's resamples. Defaults are
the config files' (`conf/env/<env>.yaml`, `conf/pilot/<pilot>.yaml`, `conf/config.yaml`).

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
from importlib.resources import files
from typing import Any

from omegaconf import OmegaConf
from omegaconf.errors import OmegaConfBaseException

RUN_DEFAULTS = {"episodes": 100, "last_n": None, "bootstrap": 10_000}  # conf/config.yaml's
NOT_SETTINGS = ("name", "id")  # a config's name is its own key; the env's gymnasium id follows from its name


@dataclass(frozen=True)
class ConditionIdentity:
    condition: str  # the canonical text (the seed excluded: it has its own column)
    condition_id: str  # 12 hex digits of the hash of condition, seed and copilot_sha
    copilot_seed: int | None  # the copilot's training seed, from its metadata (None: unknown)
    copilot_sha: str  # 12 hex digits of the checkpoint's SHA-256 ('' without a checkpoint file)

    def shared(self) -> str:
        """The condition's text without the arbitrator's settings: what every condition of one run has in common."""
        return " ".join(t for t in self.condition.split(" ") if not t.startswith("arbitrator"))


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
def _config_file(group: str, name: str) -> dict[str, Any] | None:
    """`conf/<group>/<name>.yaml` as written (interpolations unresolved); None if there is none."""
    path = files("blendbench.conf").joinpath(f"{group}/{name}.yaml")
    return OmegaConf.to_container(OmegaConf.load(str(path)), resolve=False) if path.is_file() else None


def _config_defaults(group: str, name: str, env: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """The settings of `conf/<group>/<name>.yaml`; {} if none.

    An interpolation is resolved as the run resolves it, against the run's `env`
    config over its file's (a pilot's `${oc.select:env.pilot_settings.lag_prob,0.8}`
    is 0.85 on a task that publishes 0.85); one that does not resolve here has no fixed default and is left out.
    """
    written = _config_file(group, name)
    if written is None:
        return {}
    env = {**(_config_file("env", str(env.get("name", "lunarlander"))) or {}), **env} if env is not None else {}
    root = OmegaConf.create({"env": env, group: written})
    defaults = {}
    for key in written:
        try:
            value = OmegaConf.select(root, f"{group}.{key}", throw_on_resolution_failure=True)
        except OmegaConfBaseException:  # an interpolation of a setting outside the env
            continue
        defaults[key] = OmegaConf.to_container(value, resolve=True) if OmegaConf.is_config(value) else value
    return defaults


def _differing(prefix: str, settings: Mapping[str, Any], defaults: Mapping[str, Any]) -> dict[str, str]:
    """`prefix.key=value` for each setting not at its default (a nested config counts as one value)."""
    out = {}
    for key, value in settings.items():
        if key in NOT_SETTINGS or (key in defaults and canonical(defaults[key]) == canonical(value)):
            continue
        out[f"{prefix}.{key}"] = canonical(value)
    return out


def condition_identity(
    env: Mapping[str, Any],
    pilot: Mapping[str, Any],
    copilot_name: str,
    copilot_seed: int | None,
    copilot_sha: str,
    copilot_checkpoint: str | None,
    arbitrator: Mapping[str, Any],
    seed: int,
    episodes: int,
    last_n: int | None,
    bootstrap: int,
) -> ConditionIdentity:
    """The identity of one condition from its configs (`copilot_checkpoint`: a path given instead of the shipped file)."""
    env_name = env.get("name", "lunarlander")
    arbitrator_name = arbitrator.get("name", arbitrator.get("_target_", "arbitrator"))  # a Hydra `_target_` one may have no name
    terms = {"env": env_name, "pilot": canonical(pilot["name"]), "copilot": copilot_name, "arbitrator": arbitrator_name}
    terms |= _differing("env", env, _config_defaults("env", env_name))
    terms |= _differing("pilot", pilot, _config_defaults("pilot", str(pilot["name"]), env))
    terms |= {f"arbitrator.{k}": canonical(v) for k, v in arbitrator.items() if k != "name"}
    if copilot_seed:
        terms["copilot.seed"] = str(copilot_seed)
    if copilot_checkpoint:
        terms["copilot.checkpoint"] = canonical(copilot_checkpoint)
    for key, value in {"episodes": episodes, "last_n": last_n, "bootstrap": bootstrap}.items():
        if canonical(value) != canonical(RUN_DEFAULTS[key]):
            terms[key] = canonical(value)
    condition = " ".join(f"{k}={v}" for k, v in sorted(terms.items()))
    digest = hashlib.sha256(f"{condition} seed={seed} copilot.sha256={copilot_sha}".encode()).hexdigest()[:12]
    return ConditionIdentity(condition, digest, copilot_seed, copilot_sha)
