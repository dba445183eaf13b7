"""Rebuilding a participant's lost `state.json` from their recordings, or refusing to.

A trial's recording (`<participant>/<trial>-v0/data/metadata.json`) holds the
trial exactly as the plan had it (`blendbench.trial`). When `state.json` is
gone but recordings are there, a rerun must not start a fresh state that
claims nothing (or, worse, trials the recordings do not hold): if every
recording is a trial of the plan this run asks for, the state is written again
from them (marked `rebuilt`); if any is not, the run is refused, naming it.
"""

from __future__ import annotations

import json
from pathlib import Path

from blendbench.errors import BlendbenchError
from blendbench.study.files import write_json_atomic

STATE_FILE = "state.json"


def recorded_trials(folder: Path) -> dict[str, dict]:
    """The trial (as planned) of each recording in a participant's folder: folder name -> trial dict."""
    found = {}
    for metadata in sorted(folder.glob("*-v0/data/metadata.json")):
        try:
            trial = json.loads(metadata.read_text())["blendbench"]["trial"]
        except (OSError, UnicodeDecodeError, ValueError, KeyError, TypeError):
            raise BlendbenchError(f"{metadata} is not a blendbench trial recording's metadata: move that folder away") from None
        found[metadata.parent.parent.name] = trial
    return found


def rebuild_lost_state(folder: Path, participant: str, plan: list[dict]) -> None:
    """Write `folder/state.json` again from the recordings there, if they are all trials of `plan`; else refuse."""
    recorded = recorded_trials(folder)
    if not recorded:
        return
    foreign = [name for name, trial in recorded.items() if trial not in plan]
    if foreign:
        raise BlendbenchError(
            f"{participant}'s {STATE_FILE} is missing and the recordings {', '.join(foreign)} are not trials of this run's plan "
            f"(other episodes, seeds or arbitrators): restore {folder / STATE_FILE}, run with the config that made them, "
            "or use a new participant id"
        )
    print(f"{participant}: {STATE_FILE} was missing: rebuilt from {len(recorded)} recording(s) in {folder}")
    write_json_atomic(folder / STATE_FILE, {
        "participant": participant, "created": "unknown (rebuilt)", "plan": plan, "completed": [], "sessions": [],
        "rebuilt": f"from the recordings {', '.join(recorded)}",
    })
