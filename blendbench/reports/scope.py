"""What a table covers, in words ("100 episodes per condition, seeds 0, 1, 2"), and the order pilots are shown in."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from blendbench.reports.selection import PILOTS


def pilot_order(pilot: str) -> tuple[int, str]:
    """The published pilots in `selection.PILOTS` order, any other after them by name."""
    return (PILOTS.index(pilot) if pilot in PILOTS else len(PILOTS), pilot)


def rows_scope(rows: Sequence[Mapping[str, str]]) -> str:
    """What leaderboard rows were run with: '100 episodes per condition, seed 0' (or 'seeds 0, 1')."""
    episodes = sorted({r["last_n"] or r["episodes"] for r in rows}, key=int)
    seeds = sorted({r["seed"] for r in rows}, key=int)
    return f"{' or '.join(episodes)} episodes per condition, seed{'s' if len(seeds) > 1 else ''} {', '.join(seeds)}"


def records_scope(records: Sequence[Mapping[str, Any]]) -> tuple[str, str]:
    """(episodes per condition and seed, the seeds) of per-episode records, as text."""
    episodes = sorted({str(r["last_n"] or r["episodes"]) for r in records}, key=int)
    seeds = sorted({str(r["seed"]) for r in records}, key=int)
    return " or ".join(episodes), ", ".join(seeds)
