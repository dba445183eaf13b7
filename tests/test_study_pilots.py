"""The recorded-human pilots, on recordings of a simulated pilot: `recorded` replays, `cloned` imitates."""

import json

import numpy as np
import pytest
import torch

from blendbench.errors import BlendbenchError
from blendbench.evaluation.condition import Condition, evaluate
from blendbench.pilots import make_pilot
from blendbench.study.cloning import train_clone
from blendbench.study.recording import read_dataset
from blendbench.study.session import run_session
from test_study_support import LinearCopilot, answers, study_config

ENV = {"name": "lunarlander", "flat": False, "throttle": 0.75, "max_steps": 150}


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    """A simulated participant (laggy pilot) with 4 episodes per trial; returns their folder."""
    root = tmp_path_factory.mktemp("recorded")
    run_session(study_config("participant=S01", "episodes=4", "training_episodes=4"), root, LinearCopilot(), ask=answers())
    return root / "S01"


def fly(pilot, arbitrator, seed, episodes):
    return evaluate(Condition(ENV, pilot, arbitrator, seed=seed, episodes=episodes, bootstrap=10), LinearCopilot()).episode_log


def test_replaying_a_trial_under_its_own_arbitrator_gives_back_the_same_episodes(recorded):
    metadata, episodes = read_dataset(recorded / "BL1-v0")
    seed = metadata["blendbench"]["trial"]["seed"]
    replayed = fly({"name": "recorded", "dataset": str(recorded / "BL1-v0")}, {"name": "bl"}, seed, len(episodes))
    for original, again in zip(episodes, replayed):
        np.testing.assert_array_equal(again.states, original.episode.states)
        assert again.outcome == original.episode.outcome


def test_replaying_under_another_arbitrator_gives_the_recorded_inputs_step_by_step(recorded):
    metadata, episodes = read_dataset(recorded / "BL1-v0")
    replayed = fly({"name": "recorded", "dataset": str(recorded / "BL1-v0")}, {"name": "abeta", "beta": 0.7},
                   metadata["blendbench"]["trial"]["seed"], 2)
    for original, again in zip(episodes, replayed):
        given = original.episode.pilot_actions
        n = min(len(given), again.steps)
        assert np.array_equal(again.pilot_actions[:n], given[:n])
        assert set(again.pilot_actions[n:]) <= {0}  # after the recording ends: no input


def test_the_recorded_pilot_fails_clearly_on_a_missing_or_mismatched_recording(recorded, tmp_path):
    with pytest.raises(BlendbenchError, match="needs pilot.dataset=PATH"):
        make_pilot("recorded")
    with pytest.raises(BlendbenchError, match=f"no trial recording at {tmp_path}"):
        make_pilot({"name": "recorded", "dataset": str(tmp_path)})
    seed = read_dataset(recorded / "BL1-v0")[0]["blendbench"]["trial"]["seed"]
    with pytest.raises(BlendbenchError, match=f"is not in the recording .*run with seed={seed} and episodes <= 4"):
        fly({"name": "recorded", "dataset": str(recorded / "BL1-v0")}, {"name": "bl"}, seed + 1, 1)


@pytest.fixture(scope="module")
def clone(recorded, tmp_path_factory):
    out = tmp_path_factory.mktemp("clone") / "S01.pt"
    metadata = train_clone([recorded / "training-v0", recorded / "BL1-v0", recorded / "BL2-v0"], out, epochs=40, seed=0)
    return out, metadata


def test_cloning_writes_a_model_and_says_how_it_was_made(clone):
    out, metadata = clone
    assert json.loads(out.with_suffix(".json").read_text()) == metadata
    assert metadata["kind"] == "blendbench-clone" and metadata["source"] == "simulated"
    assert metadata["examples"] + metadata["held_out_examples"] > 500
    assert metadata["held_out_accuracy"] > 0.6  # the laggy pilot repeats itself 80% of the time
    assert "blendbench-study clone" in metadata["command"]


def test_the_cloned_pilot_flies_closed_loop_and_is_seeded(clone):
    out, _ = clone
    pilot = {"name": "cloned", "model": str(out)}
    first, again = fly(pilot, {"name": "bl"}, 7, 2), fly(pilot, {"name": "bl"}, 7, 2)
    assert [e.pilot_actions.tolist() for e in first] == [e.pilot_actions.tolist() for e in again]
    assert len(set(np.concatenate([e.pilot_actions for e in first]))) > 1


def test_the_cloned_pilot_fails_clearly_on_a_missing_or_foreign_model(clone, tmp_path):
    out, _ = clone
    with pytest.raises(BlendbenchError, match="needs pilot.model=PATH"):
        make_pilot("cloned")
    with pytest.raises(BlendbenchError, match="not found: expected a .pt file written by blendbench-study clone"):
        make_pilot({"name": "cloned", "model": str(tmp_path / "none.pt")})
    foreign = tmp_path / "foreign.pt"
    torch.save({"0.weight": torch.zeros(3, 3)}, foreign)
    foreign.with_suffix(".json").write_text(out.with_suffix(".json").read_text())
    with pytest.raises(BlendbenchError, match="takes 3 inputs: expected 15"):
        make_pilot({"name": "cloned", "model": str(foreign)})
    foreign.write_bytes(out.read_bytes())
    foreign.with_suffix(".json").write_text("{}")
    with pytest.raises(BlendbenchError, match="not a clone's metadata"):
        make_pilot({"name": "cloned", "model": str(foreign)})
