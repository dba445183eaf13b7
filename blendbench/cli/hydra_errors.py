"""Hydra's and OmegaConf's refusals of a command line, as one line in blendbench's style.

Hydra explains a bad override over several lines (the refusal, a hint, the
config search path, "Set the environment variable HYDRA_FULL_ERROR=1 ...").
`one_line` keeps what the user needs: which value, what is allowed, and Hydra's
hint where it has one (`use +arbitrator=abeta`).
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable

from blendbench.errors import BlendbenchError

NOISE = ("full_key:", "object_type=", "reference_type=", "Config search path", "provider=", "See https://hydra.cc",
         "Set the environment variable HYDRA_FULL_ERROR")


def one_line(err: BaseException, keys_at: Callable[[str], Iterable[str]] | None = None) -> BlendbenchError:
    """`err` (a HydraException or an OmegaConf error) as a one-line BlendbenchError.

    `keys_at(path)` lists the settings under `path` ('' for the top), so an
    unknown key can be answered with the keys that exist.
    """
    text = str(err)
    missing = re.search(r"Could not find '(.+)/([^/']+)'", text)
    if missing:
        group, option = missing.groups()
        options = re.findall(r"^\t(\S+)$", text.split("Available options", 1)[-1].split("Config search path")[0], flags=re.M)
        return BlendbenchError(f"unknown {group} '{option}': allowed are {', '.join(options) or '(none)'}")
    no_default = re.match(r"Could not override '([\w/.]+)'\. No match in the defaults list\.\nTo append to your default list use \+(\S+)", text)
    if no_default:
        group, typed = no_default.groups()
        return BlendbenchError(f"{typed} is not allowed: the run has no default {group} to replace; use +{typed} to add one")
    unknown = re.match(r"Could not override '([\w.]+)'\.\nTo append to your config use (\+\S+)", text)
    if unknown and keys_at is not None:
        key, hint = unknown.groups()
        parent = key.rpartition(".")[0]
        known = ", ".join(sorted(keys_at(parent)))
        return BlendbenchError(f"there is no setting '{key}': allowed {'under ' + parent if parent else 'at the top'} are {known} "
                               f"(to add a new key anyway: {hint})")
    lines = [line.strip() for line in [*text.splitlines(), *_cause_lines(err)] if line.strip()]
    lines = [line for line in lines if not line.startswith(NOISE)]
    return BlendbenchError("; ".join(line.rstrip(".") for line in lines) or type(err).__name__)


def _cause_lines(err: BaseException) -> list[str]:
    """The first line of the error `err` was raised from, if it adds anything (`Key 'foo' is not in struct`)."""
    cause = err.__cause__
    return str(cause).splitlines()[:1] if cause is not None and str(cause) else []
