"""NASA Task Load Index (Hart & Staveland 1988), asked in the terminal after a trial.

Six subscales, each rated 0-100 (the paper form has 21 marks, steps of 5; any
number in 0-100 is accepted). Raw TLX is their mean. The weighted TLX adds the
15 pairwise comparisons ("which contributed more to your workload?"): a
subscale's weight is how often it was chosen (0-5, summing to 15), and the
weighted score is sum(weight * rating) / 15. The pairs are shown in a random
order with random sides, as the procedure asks; the order comes from a seed, so
a session can be replayed.

Every question goes through an `ask(prompt) -> answer` function: `input` in a
study, a scripted function in tests.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from blendbench.errors import BlendbenchError

SUBSCALES = ("mental", "physical", "temporal", "performance", "effort", "frustration")
TITLES = {
    "mental": "Mental demand",
    "physical": "Physical demand",
    "temporal": "Temporal demand",
    "performance": "Performance",
    "effort": "Effort",
    "frustration": "Frustration",
}
QUESTIONS = {
    "mental": "How mentally demanding was the task? (0 very low, 100 very high)",
    "physical": "How physically demanding was the task? (0 very low, 100 very high)",
    "temporal": "How hurried or rushed was the pace of the task? (0 very low, 100 very high)",
    "performance": "How successful were you in accomplishing what you were asked to do? (0 perfect, 100 failure)",
    "effort": "How hard did you have to work to accomplish your level of performance? (0 very low, 100 very high)",
    "frustration": "How insecure, discouraged, irritated, stressed and annoyed were you? (0 very low, 100 very high)",
}
PAIRS = tuple(itertools.combinations(SUBSCALES, 2))  # the 15 comparisons

Ask = Callable[[str], str]


@dataclass(frozen=True)
class TLX:
    """One participant's answers after one trial; `choices` holds the winner of each pair in `PAIRS` order."""

    ratings: dict[str, float]
    choices: tuple[str, ...] | None = None

    @property
    def raw(self) -> float:
        return float(np.mean([self.ratings[s] for s in SUBSCALES]))

    @property
    def weights(self) -> dict[str, int] | None:
        if self.choices is None:
            return None
        return {s: self.choices.count(s) for s in SUBSCALES}

    @property
    def weighted(self) -> float | None:
        weights = self.weights
        if weights is None:
            return None
        return sum(weights[s] * self.ratings[s] for s in SUBSCALES) / len(PAIRS)

    def to_dict(self) -> dict:
        return {
            "ratings": self.ratings,
            "choices": list(self.choices) if self.choices is not None else None,
            "weights": self.weights,
            "raw": self.raw,
            "weighted": self.weighted,
        }

    @classmethod
    def from_dict(cls, data: Mapping) -> TLX:
        """The TLX `to_dict` wrote (the derived scores are recomputed, not trusted); else a one-line error."""
        ratings = data.get("ratings") if isinstance(data, Mapping) else None
        if not isinstance(ratings, Mapping) or any(s not in ratings for s in SUBSCALES):
            raise BlendbenchError(f"it has no ratings of the six subscales: expected an object with 'ratings': {{{', '.join(SUBSCALES)}}}")
        choices = data.get("choices")
        if choices is not None and not isinstance(choices, list):
            raise BlendbenchError(f"its choices {choices!r} are not allowed: a list of the 15 pairwise winners, or null")
        return cls({s: check_rating(s, ratings[s]) for s in SUBSCALES}, None if choices is None else check_choices(choices))


def check_rating(subscale: str, value) -> float:
    try:
        rating = float(value)
    except (TypeError, ValueError):
        raise BlendbenchError(f"TLX {subscale}={value!r} is not allowed: a rating is a number from 0 to 100") from None
    if not 0.0 <= rating <= 100.0:
        raise BlendbenchError(f"TLX {subscale}={rating:g} is not allowed: a rating is a number from 0 to 100")
    return rating


def check_choices(choices: Sequence[str]) -> tuple[str, ...]:
    """The 15 pairwise winners, each one of its pair (in `PAIRS` order)."""
    if len(choices) != len(PAIRS) or any(c not in pair for c, pair in zip(choices, PAIRS)):
        raise BlendbenchError(
            f"TLX choices {list(choices)} are not allowed: give 15 winners, each one of its pair, in the order {list(PAIRS)}"
        )
    return tuple(choices)


def ask_tlx(ask: Ask, pairwise: bool, seed: int | None = None) -> TLX:
    """Ask the six ratings, then (if `pairwise`) the 15 comparisons in a seeded random order."""
    ratings = {s: _ask_until_valid(ask, f"{TITLES[s]}: {QUESTIONS[s]} ", lambda a, s=s: check_rating(s, a)) for s in SUBSCALES}
    if not pairwise:
        return TLX(ratings)
    rng = np.random.default_rng(seed)
    winners: dict[tuple[str, str], str] = {}
    for number, index in enumerate(rng.permutation(len(PAIRS)), start=1):
        pair = PAIRS[index]
        left, right = pair if rng.random() < 0.5 else pair[::-1]
        prompt = f"({number}/15) Which contributed more to your workload?  1) {TITLES[left]}   2) {TITLES[right]}  [1/2] "
        winners[pair] = _ask_until_valid(ask, prompt, lambda a, l=left, r=right: _pick(a, l, r))
    return TLX(ratings, tuple(winners[pair] for pair in PAIRS))


def _pick(answer: str, left: str, right: str) -> str:
    choice = {"1": left, "2": right}.get(answer.strip())
    if choice is None:
        raise BlendbenchError(f"answer {answer.strip()!r} is not allowed: type 1 or 2")
    return choice


def _ask_until_valid(ask: Ask, prompt: str, parse):
    """Ask again, saying why, until `parse` accepts the answer."""
    while True:
        answer = ask(prompt)
        try:
            return parse(answer)
        except BlendbenchError as err:
            print(f"  {err}")
