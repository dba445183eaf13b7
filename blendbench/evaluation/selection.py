"""Picking the published conditions out of the per-episode records: by pilot, copilot seed and arbitrator label.

The records of one condition over its seeds are grouped on (`condition`, `copilot_sha`).
`paper_conditions` names the paper's conditions (bl, ai, hoai, Aβ at 0.3 / 0.5 / 0.7,
qblend at its best α); `best_alpha` is the α whose qblend pools the best mean reward.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from blendbench.evaluation.pooling import group_conditions

PILOTS = ("optimal", "noisy", "laggy", "noop", "sensor", "surrogate", "novice")
ORDER = {"bl": 0, "ai": 1, "hoai": 2, "abeta": 3, "qblend": 4, "ida": 5, "adaptive": 6}
PAPER_BETAS = (0.3, 0.5, 0.7)
Records = list[dict[str, Any]]


def label(record: Mapping[str, Any]) -> str:
    """`abeta beta=0.5`, `qblend alpha=0.6`, `bl`: the arbitrator and its beta / alpha."""
    params = " ".join(f"{k}={record[k]:g}" for k in ("beta", "alpha") if record.get(k) is not None)
    return f"{record['arbitrator']} {params}".strip()


def sort_key(record: Mapping[str, Any]) -> tuple:
    return (ORDER.get(record["arbitrator"], 9), record["arbitrator"], record.get("beta") or 0.0, record.get("alpha") or 0.0)


def extra_settings(record: Mapping[str, Any]) -> list[str]:
    """The condition's non-default env, pilot and copilot settings (`pilot.lag_prob=0.85`, `copilot.seed=2`, ...)."""
    return [t for t in str(record["condition"]).split(" ") if t.startswith(("env.", "pilot.", "copilot."))]


def conditions_of(records: Sequence[Mapping[str, Any]], pilot: str, copilot: str = "paper", extra: Sequence[str] = ()) -> dict[str, Records]:
    """Label -> records (all seeds) of `pilot`'s conditions with `copilot` whose extra settings are exactly `extra`, in table order."""
    chosen = [r for r in records if r["pilot"] == pilot and r["copilot"] == copilot and extra_settings(r) == list(extra)]
    groups = sorted(group_conditions(chosen).values(), key=lambda g: sort_key(g[0]))
    out: dict[str, Records] = {}
    for group in groups:
        out.setdefault(label(group[0]), group)  # one copilot checkpoint per label: the first (the records' own order)
    return out


def best_alpha(conditions: Mapping[str, Records]) -> float | None:
    """The α of the qblend condition with the best mean reward over its scored episodes (None without qblend)."""
    means = {g[0]["alpha"]: np.mean([r["reward"] for r in g if r["scored"]]) for g in conditions.values()
             if g[0]["arbitrator"] == "qblend" and g[0]["alpha"] is not None}
    return max(means, key=means.get) if means else None


def paper_labels(alpha: float | None) -> list[str]:
    """The paper's conditions, qblend at `alpha` (left out when None)."""
    labels = ["bl", "ai", "hoai"] + [f"abeta beta={b:g}" for b in PAPER_BETAS]
    return labels + ([f"qblend alpha={alpha:g}"] if alpha is not None else [])


def copilot_seeds(records: Sequence[Mapping[str, Any]], copilot: str = "paper") -> list[int]:
    """The training seeds of `copilot` in the records."""
    return sorted({int(r["copilot_seed"] or 0) for r in records if r["copilot"] == copilot})


def seed_extra(copilot_seed: int) -> list[str]:
    """The extra setting that names a copilot seed in a condition ([] for seed 0, the default)."""
    return [f"copilot.seed={copilot_seed}"] if copilot_seed else []
