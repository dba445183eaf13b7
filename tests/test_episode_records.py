"""Per-episode records: written as Parquet beside the leaderboard, and the source the leaderboard's numbers come back from."""

import csv

import numpy as np
import pyarrow.dataset as ds
from cli_helpers import run_cli

from blendbench.evaluation.episode import Episode
from blendbench.results.episode_store import read_store
from blendbench.results.leaderboard import summary_row
from blendbench.evaluation.metrics import episode_metrics
from blendbench.results.records import summaries_of


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def flight(outcome, final_x, on_pad=False):
    """A real Episode of 3 steps whose lander ends at `final_x` (pad between -0.2 and 0.2)."""
    states = np.zeros((4, 9), dtype=np.float32)
    states[-1, 0] = final_x
    a = np.array([0, 2, 2], dtype=np.int8)
    return Episode(seed=1, states=states, pilot_actions=a, copilot_actions=a, executed_actions=a, sources=np.zeros(3, dtype=np.int8),
                   rewards=np.ones(3), q_values=np.zeros((3, 6), dtype=np.float32), outcome=outcome, on_pad=on_pad,
                   terrain=np.zeros((11, 2)), pad_bounds=(-0.2, 0.2))


def test_timeouts_and_hovering_over_the_pad_are_their_own_outcomes():
    hover, away, rest = (episode_metrics(flight("timeout", 0.1)), episode_metrics(flight("timeout", 0.5)),
                         episode_metrics(flight("success", 0.1, on_pad=True)))
    assert (hover["timeout_rate"], hover["hover_rate"]) == (1.0, 1.0)
    assert (away["timeout_rate"], away["hover_rate"]) == (1.0, 0.0)
    assert (rest["timeout_rate"], rest["hover_rate"], rest["pad_rate"]) == (0.0, 0.0, 1.0)


def test_a_run_stores_every_episode_and_the_leaderboard_row_comes_back_from_them(tmp_path):
    import pandas as pd

    out = run_cli("+arbitrator=bl", "pilot=optimal", "episodes=3", "last_n=2", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    store = tmp_path / "results" / "lunarlander-episodes"
    frame = pd.read_parquet(store)
    assert len(frame) == 3 and list(frame["episode"]) == [0, 1, 2] and list(frame["scored"]) == [False, True, True]
    for column in ["condition_id", "condition", "episode_seed", "reward", "steps", "outcome", "on_pad", "timeout", "hover_over_pad",
                   "delta_actions_per_min", "copilot_share", "agreement", "copilot_sha"]:
        assert column in frame.columns, column
    assert ds.dataset(store).count_rows() == 3
    [row] = rows(tmp_path / "results" / "lunarlander.csv")
    # the optimal pilot lands on the pad every time: a rate of 1 whose Wilson interval still reaches below 1
    assert row["pad_rate"] == "1" and 0.0 < float(row["pad_rate_ci_low"]) < 1.0 and row["pad_rate_ci_high"] == "1"
    records = read_store(store)
    again = summary_row(records[0], summaries_of(records, seed=0, resamples=10_000), float(row["wall_s"]), row["commit"], row["version"])
    assert again == row  # re-aggregated from the records without flying: the same row


def test_the_same_conditions_rerun_replace_their_file_and_a_condition_rerun_elsewhere_its_records(tmp_path):
    first = run_cli("-m", "+arbitrator=bl,ai", "episodes=1", cwd=tmp_path)
    again = run_cli("+arbitrator=ai", "episodes=1", cwd=tmp_path)
    assert first.returncode == again.returncode == 0, first.stderr + again.stderr
    store = tmp_path / "results" / "lunarlander-episodes"
    assert len(list(store.glob("*.parquet"))) == 2
    records = read_store(store)
    assert sorted(r["arbitrator"] for r in records) == ["ai", "bl"]  # ai's newest records only
