"""The published paired tables: no verdict disagrees with the interval printed beside it, or with its p_Holm."""

import csv
from pathlib import Path

import pytest

BOARDS = sorted((Path(__file__).parents[1] / "leaderboards").glob("*-paired*.csv"))


def test_there_are_published_paired_tables():
    assert len(BOARDS) >= 4


@pytest.mark.parametrize("board", BOARDS, ids=lambda p: p.name)
def test_every_verdict_is_the_interval_and_the_p_beside_it(board):
    rows = list(csv.DictReader(board.open()))
    assert rows
    for row in rows:
        low, high, p_holm = float(row["ci_low"]), float(row["ci_high"]), float(row["p_holm"])
        side = "above" if low > 0 else "below" if high < 0 else "contains 0"
        better_side = "below" if row["metric"] == "crash" else "above"
        expected = "no difference" if side == "contains 0" else "better" if side == better_side else "worse"
        where = f"{board.name}: {row['pilot']} {row['condition']} vs {row['baseline']}, {row['metric']}"
        assert row["verdict"] == expected, f"{where}: [{low}, {high}] {side}, verdict {row['verdict']}"
        assert (p_holm < 0.05) == (row["verdict"] != "no difference"), f"{where}: p_Holm {p_holm}, verdict {row['verdict']}"
