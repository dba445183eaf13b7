"""The paper's protocol (Singh & Heard 2023, §III.B.3) as a list of trials for one participant.

A trial is one condition flown for a number of episodes. The config lists the
trials in the paper's order: a training block, BL1, HoAI, A0.3 / A0.5 / A0.7,
BL2, AI. Trials marked `counterbalance: true` keep their positions in that list,
but which of them comes first is the participant's row of a balanced Latin
square (`latin_square.py`), picked by the participant's number (P01 -> row 0).

Every trial has its own seed, drawn from the study seed and the trial's place in
the config (not its place in the participant's order), so every participant
meets the same episodes in the same condition.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from typing import Any

from blendbench.arbitrators import make_arbitrator
from blendbench.errors import BlendbenchError
from blendbench.seeding import episode_seeds
from blendbench.study.latin_square import order_for

PARTICIPANT_RE = re.compile(r"[A-Za-z][A-Za-z0-9_-]*?(\d+)")
MAX_PARTICIPANT_ID = 32  # a folder name and a Minari dataset id with room to spare
TRIAL_KEYS = {"name", "arbitrator", "episodes", "counterbalance", "human", "practice", "tlx"}


@dataclass(frozen=True)
class Trial:
    """One condition of the protocol.

    `index`: its place in the config's list (the tables' order of conditions).
    `human`: a person flies it (the keyboard window, physiology, a break before it);
    otherwise the copilot flies alone with a no-input pilot (the paper's AI trial).
    `practice`: a training block, recorded but not a condition of the analysis.
    `tlx`: NASA-TLX is asked after it.
    """

    name: str
    arbitrator: dict[str, Any]
    episodes: int
    seed: int
    index: int
    human: bool = True
    practice: bool = False
    tlx: bool = True

    @property
    def dataset_name(self) -> str:
        return dataset_name(self.name)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def dataset_name(trial_name: str) -> str:
    """A trial's name as Minari allows it in a dataset id (and its folder's name): `A0.3` -> `A0_3-v0`."""
    return re.sub(r"[^-\w]", "_", trial_name) + "-v0"


def participant_index(participant: str) -> int:
    """The 0-based index of a participant id that ends in its number: `P01` -> 0."""
    if not isinstance(participant, str):
        raise BlendbenchError(f"participant={participant!r} is not allowed: an id is text such as P01")
    if len(participant) > MAX_PARTICIPANT_ID:
        raise BlendbenchError(f"participant={participant[:20]}... ({len(participant)} characters) is not allowed: "
                              f"an id has at most {MAX_PARTICIPANT_ID} characters, such as P01")
    match = PARTICIPANT_RE.fullmatch(participant)
    if not match or int(match.group(1)) < 1:
        raise BlendbenchError(
            f"participant={participant!r} is not allowed: use a letter, then letters/digits, ending in the participant's "
            "number from 1 (P01, P02, ...); the number picks the participant's order of the counterbalanced trials"
        )
    return int(match.group(1)) - 1


def plan_trials(trials: Sequence[Mapping[str, Any]], participant: str, seed: int, episodes: int) -> list[Trial]:
    """The participant's trials in the order they fly them; `episodes` is the default per trial."""
    seeds = episode_seeds(seed, len(trials))
    defined = [_trial(spec, index, seeds[index], episodes) for index, spec in enumerate(trials)]
    names = [t.name for t in defined]
    if len(set(names)) != len(names) or len({t.dataset_name for t in defined}) != len(names):
        raise BlendbenchError(f"trial names {names} are not allowed: every trial needs its own name")
    slots = [i for i, spec in enumerate(trials) if spec.get("counterbalance", False)]
    ordered = list(defined)
    for slot, trial in zip(slots, order_for(participant_index(participant), [defined[i] for i in slots])):
        ordered[slot] = trial
    return ordered


def _trial(spec: Mapping[str, Any], index: int, seed: int, episodes: int) -> Trial:
    unknown = set(spec) - TRIAL_KEYS
    if unknown or "name" not in spec or "arbitrator" not in spec:
        raise BlendbenchError(
            f"trial {dict(spec)} is not allowed: a trial has name and arbitrator, optionally "
            f"{', '.join(sorted(TRIAL_KEYS - {'name', 'arbitrator'}))}"
        )
    n = spec.get("episodes", episodes)
    if not isinstance(n, int) or n < 1:
        raise BlendbenchError(f"trial {spec['name']}: episodes={n!r} is not allowed: it must be a whole number >= 1")
    arbitrator = dict(spec["arbitrator"])
    make_arbitrator(arbitrator)  # a bad arbitrator fails before anyone flies
    human, practice = bool(spec.get("human", True)), bool(spec.get("practice", False))
    return Trial(
        name=str(spec["name"]),
        arbitrator=arbitrator,
        episodes=n,
        seed=seed,
        index=index,
        human=human,
        practice=practice,
        tlx=bool(spec.get("tlx", human and not practice)),
    )
