"""Counterbalancing: a balanced Latin square (Williams design) over the participants.

Row r of the square is the order of the counterbalanced conditions for the
participant with index r (mod the number of rows). In a balanced square every
condition comes before and after every other equally often (first-order
carry-over balanced). For an even number of conditions the square has n rows;
for an odd number it needs 2n (the square and its mirror image): with the
paper's 3 conditions (A0.3, A0.5, A0.7) that is all 6 orders, one per
participant of a 6-person study.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TypeVar

T = TypeVar("T")


def balanced_latin_square(n: int) -> list[list[int]]:
    """The rows of a Williams design for `n` conditions, each a permutation of range(n)."""
    first, low, high = [0], 1, n - 1
    while len(first) < n:
        first.append(low)
        low += 1
        if len(first) < n:
            first.append(high)
            high -= 1
    rows = [[(c + shift) % n for c in first] for shift in range(n)]
    if n % 2:
        rows += [row[::-1] for row in rows]
    return rows


def order_for(index: int, conditions: Sequence[T]) -> list[T]:
    """The order of `conditions` for the participant with 0-based `index`."""
    if not conditions:
        return []
    rows = balanced_latin_square(len(conditions))
    return [conditions[i] for i in rows[index % len(rows)]]
