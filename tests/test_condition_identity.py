"""Condition identity: every setting that changes a result is part of a row's key, and the table's header names it."""

import csv
import dataclasses
import glob
from pathlib import Path

import yaml
from cli_helpers import run_cli
from hydra import compose, initialize_config_module

from blendbench.evaluation.condition import Condition
from blendbench.evaluation.identity import CopilotProvenance, identify
from blendbench.results.setting_columns import condition_of_text


BOARDS = Path(__file__).resolve().parents[1] / "leaderboards"


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def identity(copilot_seed=0, copilot_sha="abc", copilot_checkpoint=None, **changes):
    """The identity of the default laggy Aβ condition with `changes` to its settings and copilot."""
    args = dict(env={"name": "lunarlander", "throttle": 0.75, "flat": False, "max_steps": 1000}, pilot={"name": "laggy", "lag_prob": 0.8, "base": "optimal"},
                arbitrator={"name": "abeta", "beta": 0.5}, seed=0, episodes=100, last_n=None, bootstrap=10_000)
    return identify(Condition(**(args | changes)), CopilotProvenance("paper", copilot_seed, copilot_sha, copilot_checkpoint))


def test_the_condition_text_names_only_non_default_settings_sorted():
    assert identity().condition == "arbitrator=abeta arbitrator.beta=0.5 copilot=paper env=lunarlander pilot=laggy"
    changed = identity(env={"name": "lunarlander", "throttle": 0.9}, pilot={"name": "laggy", "lag_prob": 0.85, "base": "sensor"},
                       copilot_seed=2, episodes=20, last_n=5, bootstrap=100)
    assert changed.condition == ("arbitrator=abeta arbitrator.beta=0.5 bootstrap=100 copilot=paper copilot.seed=2 env=lunarlander "
                                 "env.throttle=0.9 episodes=20 last_n=5 pilot=laggy pilot.base=sensor pilot.lag_prob=0.85")
    assert changed.shared().startswith("bootstrap=100 copilot=paper copilot.seed=2")


def test_every_setting_changes_the_condition_id_and_the_same_condition_keeps_it():
    base = identity().condition_id
    assert identity().condition_id == base and len(base) == 12
    variants = [dict(seed=1), dict(copilot_sha="abd"), dict(copilot_seed=1), dict(episodes=20), dict(last_n=30), dict(bootstrap=100),
                dict(arbitrator={"name": "abeta", "beta": 0.7}), dict(pilot={"name": "laggy", "lag_prob": 0.85, "base": "optimal"}),
                dict(env={"name": "lunarlander", "throttle": 0.9}), dict(env={"name": "lunarlander", "max_steps": 500}),
                dict(env={"name": "lunarlander", "flat": True}), dict(copilot_checkpoint="runs/mine.pt")]
    ids = {identity(**v).condition_id for v in variants}
    assert base not in ids and len(ids) == len(variants)


def test_runs_differing_only_in_lag_prob_or_throttle_give_separate_rows_and_a_rerun_replaces_its_own(tmp_path):
    args = ("+arbitrator=abeta", "beta=0.5", "pilot=laggy", "episodes=2")
    outs = [run_cli(*args, "pilot.lag_prob=0.85", cwd=tmp_path), run_cli(*args, cwd=tmp_path),
            run_cli(*args, "env.throttle=0.9", cwd=tmp_path), run_cli(*args, "pilot.lag_prob=0.85", cwd=tmp_path)]
    assert all(o.returncode == 0 for o in outs), [o.stderr for o in outs]
    board = rows(tmp_path / "results" / "lunarlander.csv")
    assert len(board) == 3 and len({r["condition_id"] for r in board}) == 3
    assert sorted(r["condition"].split("episodes=2 ")[1] for r in board) == ["pilot=laggy", "pilot=laggy", "pilot=laggy pilot.lag_prob=0.85"]
    assert any("env.throttle=0.9" in r["condition"] for r in board)
    title = outs[0].stdout.splitlines()[0]
    assert "pilot.lag_prob=0.85" in title and "episodes=2" in title and "sha256" in title


def test_copilot_seed_selects_a_shipped_training_seed_and_is_its_own_condition(tmp_path):
    args = ("+arbitrator=ai", "episodes=1")
    seeds = [run_cli(*args, "copilot=paper", f"copilot.seed={k}", cwd=tmp_path) for k in (0, 3)]
    assert all(o.returncode == 0 for o in seeds), [o.stderr for o in seeds]
    board = rows(tmp_path / "results" / "lunarlander.csv")
    assert sorted(r["copilot_seed"] for r in board) == ["0", "3"] and len({r["copilot_sha"] for r in board}) == 2
    assert "copilot.seed=3" in seeds[1].stdout.splitlines()[0]
    missing = run_cli(*args, "copilot.seed=9", cwd=tmp_path)
    assert missing.returncode == 2 and missing.stderr.count("\n") == 1 and "copilot.seed=9" in missing.stderr


def test_a_reddy_copilot_s_training_seed_is_chosen_by_copilot_seed_and_seed_0_keeps_its_condition(tmp_path):
    args = ("copilot=reddy_laggy", "pilot=laggy", "+arbitrator=qblend", "alpha=0.7", "episodes=1")
    seeds = [run_cli(*args, f"copilot.seed={k}", cwd=tmp_path) for k in (0, 4)]
    assert all(o.returncode == 0 for o in seeds), [o.stderr for o in seeds]
    board = rows(tmp_path / "results" / "lunarlander.csv")
    assert sorted(r["copilot_seed"] for r in board) == ["0", "4"] and len({r["copilot_sha"] for r in board}) == 2
    seed0 = next(r for r in board if r["copilot_seed"] == "0")
    assert "copilot.seed" not in seed0["condition"]  # the shipped seed's condition is the one the published boards hold
    seed4 = next(r for r in board if r["copilot_seed"] == "4")
    assert "copilot=reddy_laggy copilot.seed=4" in seed4["condition"] and "copilot.seed=4" in seeds[1].stdout.splitlines()[0]


def published_rows(every=20):
    """Every `every`th row of each published leaderboard that holds conditions."""
    for path in sorted(glob.glob(str(BOARDS / "*.csv"))):
        yield from (row for row in rows(path)[::every] if "condition_id" in row)


def command_line(row):
    """The overrides that compose a published row's condition, read back from its `condition` text and seed, and its
    arbitrator's config (written as its terms say: a run from Python may have given only a name, where
    `+arbitrator=<name>` would add the YAML's parameters). The copilot's name and training seed are its provenance's."""
    terms = dict(t.split("=", 1) for t in row["condition"].split(" "))
    picks = [f"env={terms.pop('env')}", f"pilot={terms.pop('pilot')}", f"seed={row['seed']}"]
    terms.pop("copilot"), terms.pop("copilot.seed", None)
    arbitrator = {"name": terms.pop("arbitrator")} | {k.split(".", 1)[1]: yaml.safe_load(terms.pop(k)) for k in list(terms) if k.startswith("arbitrator.")}
    return picks + [f"{k}={v.replace('=', ':')}" for k, v in terms.items()], arbitrator  # a nested {k=v} config as Hydra's {k:v}


def test_published_rows_keep_their_condition_id_when_run_again_from_their_command_line():
    """The published leaderboards' condition_id column is the reference: a sample of every board's rows, each composed
    by Hydra from its own command line and built as a run builds it (`Condition.from_config`), keep their text and id."""
    checked = 0
    with initialize_config_module("blendbench.conf", version_base="1.3"):
        for row in published_rows():
            overrides, arbitrator = command_line(row)
            condition = Condition.from_config(compose("config", overrides), arbitrator)
            seed = int(row["copilot_seed"]) if row["copilot_seed"] else None
            identity = identify(condition, CopilotProvenance(row["copilot"], seed, row["copilot_sha"]))
            assert (identity.condition, identity.condition_id) == (row["condition"], row["condition_id"])
            checked += 1
    assert checked > 80


def test_published_conditions_read_back_from_their_text_keep_their_id():
    """The reader of records written before the setting columns (results/setting_columns.py) rebuilds each published
    condition from its text, every setting it leaves out at its default: the same condition, so the same text and id."""
    checked = 0
    for row in published_rows(every=3):
        condition, checkpoint = condition_of_text(row["condition"])
        condition = dataclasses.replace(condition, seed=int(row["seed"]))
        seed = int(row["copilot_seed"]) if row["copilot_seed"] else None
        identity = identify(condition, CopilotProvenance(row["copilot"], seed, row["copilot_sha"], checkpoint))
        assert (identity.condition, identity.condition_id) == (row["condition"], row["condition_id"])
        checked += 1
    assert checked > 500
