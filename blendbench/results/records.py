"""Per-episode records: one flat row per episode of a condition, the source of every summary and comparison.

A record holds the condition's identity and its familiar columns (pilot,
arbitrator, beta, alpha, ...), the episode's index and seed, its outcome, and
every per-episode metric of `metrics.py`. `scored` marks the episodes a
summary uses (all of them, or the last `last_n`). `episode_store.py` keeps them
as Parquet; `summaries_of` turns a condition's records back into the summaries
the leaderboard shows, with the same numbers as the run that flew them.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import blendbench
from blendbench.evaluation.condition import ConditionResult
from blendbench.evaluation.metrics import METRICS, Summary, episode_metrics, summarize_metrics
from blendbench.provenance import git_commit

IDENTITY_COLUMNS = ("condition_id", "condition", "env", "pilot", "copilot", "copilot_seed", "copilot_sha", "arbitrator",
                    "beta", "alpha", "params", "seed", "episodes", "last_n", "bootstrap")
EPISODE_COLUMNS = ("episode", "episode_seed", "scored", "steps", "outcome", "on_pad", "timeout", "hover_over_pad")


def _params_text(params: Mapping[str, Any]) -> str:
    """The arbitrator's parameters other than beta and alpha (which have columns of their own), as `k=v` sorted: floats to 6 digits, the rest exact."""
    return " ".join(f"{k}={v:.6g}" if isinstance(v, float) else f"{k}={v}" for k, v in sorted(params.items()) if k not in ("beta", "alpha"))


def identity_columns(result: ConditionResult) -> dict[str, Any]:
    """The columns that say which condition a row or record belongs to."""
    identity = result.identity
    return {
        "condition_id": identity.condition_id,
        "condition": identity.condition,
        "env": result.env,
        "pilot": result.pilot,
        "copilot": result.copilot,
        "copilot_seed": identity.copilot_seed,
        "copilot_sha": identity.copilot_sha,
        "arbitrator": result.arbitrator,
        "beta": float(result.params["beta"]) if "beta" in result.params else None,
        "alpha": float(result.params["alpha"]) if "alpha" in result.params else None,
        "params": _params_text(result.params),
        "seed": int(result.seed),
        "episodes": int(result.episodes),
        "last_n": result.last_n,
        "bootstrap": int(result.bootstrap),
    }


def episode_records(result: ConditionResult) -> list[dict[str, Any]]:
    """One record per episode of `result` (its `episode_log`), in episode order."""
    ident = identity_columns(result) | {"commit": git_commit(), "version": blendbench.__version__}
    first_scored = len(result.episode_log) - (result.last_n or len(result.episode_log))
    records = []
    for i, ep in enumerate(result.episode_log):
        metrics = episode_metrics(ep)
        records.append(ident | {
            "episode": i,
            "episode_seed": int(ep.seed),
            "scored": i >= first_scored,
            "steps": ep.steps,
            "outcome": ep.outcome,
            "on_pad": bool(ep.on_pad),
            "timeout": ep.outcome == "timeout",
            "hover_over_pad": bool(metrics["hover_rate"]),
        } | metrics)
    return records


def summaries_of(records: Sequence[Mapping[str, Any]], seed: int, resamples: int) -> dict[str, Summary]:
    """The summaries of the scored records (one condition's, in episode order), as `evaluate_condition` computes them."""
    scored = [r for r in records if r["scored"]]
    return summarize_metrics({m: [float(r[m]) for r in scored] for m in METRICS}, seed, resamples)
