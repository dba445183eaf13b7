"""One condition gives bit-identical records on every supported Python (3.11, 3.12, 3.13).

`tests/reference/abeta_laggy_records.json` holds the per-episode records of
`blendbench +arbitrator=abeta beta=0.5 pilot=laggy episodes=20 seed=0`, floats
as `float.hex`, written on Python 3.11. CI runs this test on 3.11 and on 3.13
(`.ci/run`), so a Python, numpy or torch build that moves a single bit of an
episode fails here.
"""

import json
import math
import sys
from pathlib import Path

import pyarrow.parquet as pq

from cli_helpers import run_cli

REFERENCE = Path(__file__).parent / "reference" / "abeta_laggy_records.json"


def _encoded(value):
    """A record's value as the reference stores it: floats exact (hex), NaN as null."""
    if isinstance(value, float):
        return None if math.isnan(value) else value.hex()
    return value


def test_the_same_condition_gives_bit_identical_records(tmp_path):
    reference = json.loads(REFERENCE.read_text())
    args = reference["command"].split()[1:]
    result = run_cli(*args, "leaderboard.path=" + str(tmp_path / "b" / "lunarlander.csv"), cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert "170.5 ± 125.0" in result.stdout and "0.55 [0.34, 0.74]" in result.stdout, result.stdout

    [shard] = (tmp_path / "b" / "lunarlander-episodes").glob("*.parquet")
    records = pq.read_table(shard).to_pylist()
    assert len(records) == len(reference["records"])
    python = f"{sys.version_info.major}.{sys.version_info.minor}"
    for episode, (record, expected) in enumerate(zip(records, reference["records"])):
        got = {key: _encoded(record[key]) for key in expected}
        assert got == expected, f"episode {episode} differs on Python {python}"
