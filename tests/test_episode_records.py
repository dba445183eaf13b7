"""Per-episode records: written as Parquet beside the leaderboard, and the source the leaderboard's numbers come back from."""

import csv
import shutil
from pathlib import Path

import numpy as np
import pyarrow.dataset as ds
import pyarrow.parquet as pq
from cli_helpers import run_cli

from blendbench.copilots.ddqn.copilot import Copilot
from blendbench.evaluation.condition import Condition, evaluate
from blendbench.evaluation.episode import Episode
from blendbench.results import read_records  # as docs/concepts.md reads them
from blendbench.results.episode_store import read_store, write_run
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
    records = read_records(store).to_pylist()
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


def test_every_setting_is_a_typed_column_of_the_records_and_the_row(tmp_path):
    out = run_cli("+arbitrator=abeta", "beta=0.3", "pilot.lag_prob=0.85", "env.throttle=0.9", "episodes=2", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    [path] = (tmp_path / "results" / "lunarlander-episodes").glob("*.parquet")
    table = pq.read_table(path)
    types = {name: str(table.schema.field(name).type) for name in table.schema.names if "." in name}
    assert types == {"arbitrator.beta": "double", "copilot.checkpoint": "null", "copilot.seed": "int64", "env.flat": "bool",
                     "env.max_steps": "int64", "env.scoring": "string", "env.throttle": "double", "pilot.base": "string",
                     "pilot.lag_prob": "double"}
    first = table.slice(0, 1).to_pylist()[0]
    assert (first["pilot.lag_prob"], first["env.throttle"], first["env.max_steps"], first["pilot.base"]) == (0.85, 0.9, 1000, "optimal")
    [row] = rows(tmp_path / "results" / "lunarlander.csv")
    assert (row["pilot.lag_prob"], row["env.throttle"], row["arbitrator.beta"], row["copilot.seed"]) == ("0.85", "0.9", "0.3", "0")


def test_read_records_counts_a_condition_rerun_among_others_once(tmp_path):
    import pandas as pd

    copilot = Copilot.load()
    laggy = {"name": "laggy", "base": "optimal"}
    bl, ai = (evaluate(Condition({"name": "lunarlander"}, laggy, {"name": name}, episodes=2, bootstrap=10), copilot) for name in ("bl", "ai"))
    write_run(tmp_path, [bl])
    write_run(tmp_path, [bl, ai])  # a second file holds bl's records again
    assert len(pd.read_parquet(tmp_path)) == 6  # what the files hold: bl's episodes twice
    frame = read_records(tmp_path).to_pandas()
    assert len(frame) == 4 and sorted(frame.groupby("arbitrator").size().items()) == [("ai", 2), ("bl", 2)]
    assert set(frame["pilot.lag_prob"]) == {0.8}


def test_records_written_before_the_setting_columns_get_them_from_their_condition_text(tmp_path):
    published = Path(__file__).resolve().parents[1] / "leaderboards" / "lunarlander-episodes"
    [path] = [p for p in sorted(published.glob("*.parquet"))
              if any("pilot.lag_prob=0.85" in c for c in pq.read_table(p, columns=["condition"]).column("condition").to_pylist())][:1]
    assert not any("." in name for name in pq.read_schema(path).names)  # written before the columns
    shutil.copy(path, tmp_path)
    frame = read_records(tmp_path).to_pandas()
    tuned = frame[frame["condition"].str.contains("pilot.lag_prob=0.85")]
    assert len(tuned) and set(tuned["pilot.lag_prob"]) == {0.85} and set(tuned["env.throttle"]) == {0.75}  # a default the text leaves out
    assert len(frame) == len(read_store(tmp_path)) and frame[["env.max_steps", "pilot.base", "copilot.seed"]].notna().all().all()
