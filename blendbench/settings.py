"""The type and range of each setting of a condition, declared beside the parameter it sets.

A pilot or arbitrator class lists its constructor's parameters in `settings`
(`registry.Registered`), the lander its env settings in `SETTINGS`
(`envs/lunar_lander.py`). The factories (`make_pilot`, `make_arbitrator`,
`envs.landers.lander_settings`) check every given value against its `Setting`
before anything is built, and the run flies and identifies the value `check`
returns (an int given for a number is a float), so a mistake is one line naming
the value and what is allowed, and one condition has one identity.

The plain checks under it (`whole_number`, `number`, `seed_number`, `flag`) serve
every command's own settings too (`run_settings`, the study's, calibration's).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from blendbench.errors import BlendbenchError

MAX_SEED = 2**63 - 1  # the Parquet store's seed columns are int64 (evaluation/episode_store.py); SeedSequence takes any int >= 0


def whole_number(key: str, value: Any, minimum: int) -> int:
    """`value` if it is an int (not a bool) >= `minimum`, else a one-line error naming `key`."""
    if type(value) is not int or value < minimum:
        raise BlendbenchError(f"{key}={shown(value)} is not allowed: {key} must be a whole number >= {minimum}")
    return value


def number(key: str, value: Any) -> float:
    """`value` if it is a number (an int or a float, not a bool or a string), else a one-line error."""
    if type(value) not in (int, float):
        raise BlendbenchError(f"{key}={shown(value)} is not allowed: {key} must be a number, e.g. {key}=0.5")
    return float(value)


def seed_number(key: str, value: Any) -> int:
    """`value` if it is a whole number in 0..MAX_SEED (what the RNG and the per-episode store take), else a one-line error."""
    if type(value) is not int or not 0 <= value <= MAX_SEED:
        raise BlendbenchError(f"{key}={shown(value)} is not allowed: {key} must be a whole number >= 0 and <= {MAX_SEED} (2^63 - 1)")
    return value


def flag(key: str, value: Any) -> bool:
    """`value` if it is true or false, else a one-line error."""
    if type(value) is not bool:
        raise BlendbenchError(f"{key}={shown(value)} is not allowed: {key} must be true or false")
    return value


def shown(value: Any) -> str:
    """A value as the user typed it: `true`, `abc`, `1.5`, `null`."""
    if isinstance(value, bool):
        return str(value).lower()
    if value is None:
        return "null"
    return str(value)


@dataclass(frozen=True)
class Setting:
    """What one setting takes: `kind` is number, whole, flag, choice, text or pair (an increasing [low, high])."""

    kind: str
    low: float = -math.inf
    high: float = math.inf
    open_low: bool = False  # `low` itself is not allowed
    open_high: bool = False
    choices: tuple[str, ...] = ()
    nullable: bool = False  # null is allowed (a text: "null: the shipped file")
    why: str = ""  # said after the range: "(the side engines fire above 0.5)"

    def check(self, key: str, value: Any) -> Any:
        """`value` as the run uses it, or a one-line error naming `key`, the value and what is allowed."""
        name = key.rsplit(".", 1)[-1]
        if value is None and self.nullable:
            return None
        if self.kind == "flag":
            return flag(key, value)
        if self.kind == "whole":
            return self._whole(key, name, value)
        if self.kind == "number":
            return self._number(key, name, value)
        if self.kind == "pair":
            return self._pair(key, name, value)
        if self.kind == "choice" and value not in self.choices:
            raise BlendbenchError(f"{key}={value!r} is not allowed: allowed are {', '.join(self.choices)}")
        if self.kind == "text" and (not isinstance(value, str) or not value):
            raise BlendbenchError(f"{key}={shown(value)} is not allowed: {name} must be a text{' or null' if self.nullable else ''}")
        return value

    def _whole(self, key: str, name: str, value: Any) -> int:
        value = whole_number(key, value, int(self.low))
        if value > self.high:
            raise BlendbenchError(f"{key}={value} is not allowed: {name} must be a whole number in {int(self.low)}..{int(self.high)}")
        return value

    def _number(self, key: str, name: str, value: Any) -> float:
        if type(value) not in (int, float):
            raise BlendbenchError(f"{key}={shown(value)} is not allowed: {name} must be a number{self._span(' ')}{self._why()}")
        value = float(value)
        if not (math.isfinite(value) and self._holds(value)):
            raise BlendbenchError(f"{key}={value} is not allowed: {name} must be {self._span('') or 'finite'}{self._why()}")
        return value

    def _pair(self, key: str, name: str, value: Any) -> list[float]:
        pair = list(value) if isinstance(value, (list, tuple)) else []
        if len(pair) != 2 or any(type(v) not in (int, float) or not math.isfinite(v) for v in pair) or not pair[0] < pair[1]:
            raise BlendbenchError(f"{key}={shown(value)} is not allowed: {name} is [low, high], two numbers with high > low")
        return [float(v) for v in pair]

    def _holds(self, value: float) -> bool:
        above = value > self.low if self.open_low else value >= self.low
        below = value < self.high if self.open_high else value <= self.high
        return above and below

    def _span(self, lead: str) -> str:
        """The allowed range as the messages say it ('in [0, 1]', '> 0', '' for any finite number), after `lead`."""
        low, high = math.isfinite(self.low), math.isfinite(self.high)
        if low and high:
            return f"{lead}in {'(' if self.open_low else '['}{self.low:g}, {self.high:g}{')' if self.open_high else ']'}"
        if low:
            return f"{lead}{'>' if self.open_low else '>='} {self.low:g}"
        if high:
            return f"{lead}{'<' if self.open_high else '<='} {self.high:g}"
        return ""

    def _why(self) -> str:
        return f" {self.why}" if self.why else ""


def number_in(low: float = -math.inf, high: float = math.inf, *, open_low: bool = False, open_high: bool = False, why: str = "") -> Setting:
    """A finite number in [low, high] (an end left out with `open_low` / `open_high`)."""
    return Setting("number", low, high, open_low, open_high, why=why)


def whole_in(low: int, high: float = math.inf) -> Setting:
    """A whole number (not a bool, not 2.0) in low..high."""
    return Setting("whole", low, high)


def one_of(*choices: str) -> Setting:
    return Setting("choice", choices=choices)


UNIT = number_in(0.0, 1.0)  # a probability, β, α
FLAG = Setting("flag")
TEXT = Setting("text")  # a name
PATH = Setting("text", nullable=True)  # a file path, or null for the shipped one
PAIR = Setting("pair")


def checked(prefix: str, declared: Mapping[str, Setting], given: Mapping[str, Any]) -> dict[str, Any]:
    """`given` with each declared setting's value checked and normalised (`prefix` heads the keys the errors name);
    a setting that is not declared is passed on as it is, for the constructor to take or refuse."""
    return {key: declared[key].check(f"{prefix}{key}", value) if key in declared else value for key, value in given.items()}
