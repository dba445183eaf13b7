"""A participant's state file, `<study>/<participant>/state.json`: the plan they fly and where they are in it.

The plan (every trial, in the participant's order, with its arbitrator,
episodes and seed) is written when the participant's first session starts; a
later session must ask for the same plan, so a resumed study cannot silently
change protocol half-way. A trial is done when its recording folder exists
(it appears in one `os.replace`) and, if it asks for NASA-TLX, its `tlx.json`
does too; `completed` in the file mirrors that after every trial.
"""

from __future__ import annotations

import datetime
from collections.abc import Sequence
from pathlib import Path

from blendbench.errors import BlendbenchError
from blendbench.study.files import read_json, write_json_atomic
from blendbench.study.protocol import Trial

STATE_FILE = "state.json"


class ParticipantState:
    """The plan of one participant and the folder their trials go to."""

    def __init__(self, folder: Path, participant: str, trials: Sequence[Trial], data: dict):
        self.folder = folder
        self.participant = participant
        self.trials = list(trials)
        self.data = data

    @classmethod
    def open(cls, folder: Path, participant: str, trials: Sequence[Trial]) -> ParticipantState:
        """The participant's state, created on their first session; a different plan is an error."""
        plan = [t.to_dict() for t in trials]
        path = folder / STATE_FILE
        if path.exists():
            data = read_json(path, "participant state file")
            if data.get("plan") != plan:
                raise BlendbenchError(
                    f"{participant} started with another plan ({path}): {_names(data.get('plan', []))}, this run asks for "
                    f"{_names(plan)} (or other episodes, seeds or arbitrators); restore that config or use a new participant id"
                )
        else:
            data = {"participant": participant, "created": _now(), "plan": plan, "completed": [], "sessions": []}
        state = cls(folder, participant, trials, data)
        state.data["sessions"].append({"started": _now()})
        state.save()
        return state

    def trial_folder(self, trial: Trial) -> Path:
        return self.folder / trial.dataset_name

    def flown(self, trial: Trial) -> bool:
        return self.trial_folder(trial).is_dir()

    def done(self, trial: Trial) -> bool:
        return self.flown(trial) and (not trial.tlx or (self.trial_folder(trial) / "tlx.json").is_file())

    def position(self, trial: Trial) -> int:
        """The trial's place in the participant's order (0 is the first)."""
        return self.trials.index(trial)

    def save(self) -> None:
        self.data["completed"] = [t.name for t in self.trials if self.done(t)]
        self.data["sessions"][-1]["saved"] = _now()
        write_json_atomic(self.folder / STATE_FILE, self.data)


def _names(plan) -> list[str]:
    return [t.get("name") for t in plan]


def _now() -> str:
    return datetime.datetime.now().astimezone().isoformat(timespec="seconds")
