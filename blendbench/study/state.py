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
        if not path.exists() and folder.is_dir():
            from blendbench.study.state_rebuild import rebuild_lost_state

            rebuild_lost_state(folder, participant, plan)  # refuses recordings of another plan
        if path.exists():
            data = read_planned_state(path, participant, plan)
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


STATE_KEYS = {"participant": str, "created": str, "plan": list, "completed": list, "sessions": list}


def read_state(path: Path, participant: str) -> dict:
    """`participant`'s state file at `path`, checked to have the shape `open` writes and to be theirs (else one line)."""
    data = read_json(path, "participant state file")
    problem = _shape_problem(data)
    if problem:
        raise BlendbenchError(
            f"participant state file {path} is not a blendbench state ({problem}): expected a JSON object with "
            f"{', '.join(STATE_KEYS)}; move it away and run again to rebuild it from the recordings"
        )
    if data["participant"] != participant:
        raise BlendbenchError(
            f"participant state file {path} is {data['participant']}'s, not {participant}'s: put it back in "
            f"{data['participant']}'s folder, or move it away and run again to rebuild it from {participant}'s recordings"
        )
    return data


def read_planned_state(path: Path, participant: str, plan: list[dict]) -> dict:
    """`participant`'s state file at `path` (`read_state`), refused in one line saying what differs if it has another plan."""
    data = read_state(path, participant)
    if data["plan"] != plan:
        raise BlendbenchError(
            f"{participant} started with another plan ({path}): {plan_difference(data['plan'], plan)}; "
            "restore that config or use a new participant id"
        )
    return data


def _shape_problem(data) -> str:
    """What is wrong with a state file's content; '' if nothing."""
    if not isinstance(data, dict):
        return f"it holds a JSON {type(data).__name__}"
    for key, kind in STATE_KEYS.items():
        if not isinstance(data.get(key), kind):
            return f"'{key}' is {'missing' if key not in data else 'a ' + type(data[key]).__name__}, not a {kind.__name__}"
    if not all(isinstance(t, dict) for t in data["plan"]) or not all(isinstance(s, dict) for s in data["sessions"]):
        return "its plan or sessions hold something other than objects"
    return ""


def plan_difference(before: list[dict], after: list[dict]) -> str:
    """What differs between two plans: the trials' names, else each changed trial's settings (`BL1: episodes 100 -> 5`)."""
    names = [[t.get("name") for t in plan] for plan in (before, after)]
    if names[0] != names[1]:
        return f"its trials were {names[0]}, this run's are {names[1]}"
    return "; ".join(
        f"{new['name']}: " + ", ".join(f"{key} {old.get(key)!r} -> {new.get(key)!r}"
                                      for key in sorted({*old, *new}) if old.get(key) != new.get(key))
        for old, new in zip(before, after) if old != new
    )


def _now() -> str:
    return datetime.datetime.now().astimezone().isoformat(timespec="seconds")
