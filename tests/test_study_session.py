"""A participant's session, flown by a simulated pilot: recordings read back with Minari, resuming, the state file."""

import hashlib
import json

import minari
import numpy as np
import pytest

from blendbench.errors import BlendbenchError
from blendbench.study.recording import read_dataset
from blendbench.study.session import run_session
from test_study_support import LinearCopilot, answers, study_config

TRIALS = ["training", "BL1", "HoAI", "A0_3", "A0_5", "A0_7", "BL2", "AI"]


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    """One participant's full session (simulated laggy pilot, 2 episodes per trial)."""
    root = tmp_path_factory.mktemp("study")
    run_session(study_config("participant=S01"), root, LinearCopilot(), ask=answers(rating=40))
    return root


def test_a_session_records_every_trial_as_a_minari_dataset(study, monkeypatch):
    monkeypatch.setenv("MINARI_DATASETS_PATH", str(study))
    assert sorted(minari.list_local_datasets()) == sorted(f"S01/{t}-v0" for t in TRIALS)
    dataset = minari.load_dataset("S01/HoAI-v0")
    meta = dataset.storage.metadata
    assert meta["source"] == "simulated" and meta["blendbench"]["pilot"]["name"] == "laggy"
    assert meta["blendbench"]["trial"]["arbitrator"] == {"name": "hoai"} and meta["blendbench"]["position"] == 2
    assert dataset.total_episodes == 2
    state = json.loads((study / "S01" / "state.json").read_text())
    assert state["completed"] == ["training", "BL1", "HoAI", "A0.3", "A0.5", "A0.7", "BL2", "AI"]
    assert not (study / "S01" / ".partial").exists()


def test_every_step_is_recorded_and_aligned(study, monkeypatch):
    monkeypatch.setenv("MINARI_DATASETS_PATH", str(study))
    dataset = minari.load_dataset("S01/HoAI-v0")
    for episode in dataset.iterate_episodes():
        steps = len(episode.actions)
        infos = episode.infos
        assert episode.observations.shape == (steps + 1, 9)
        assert infos["pilot_action"][0] == -1 and infos["source"][0] == ""
        pilot, copilot = infos["pilot_action"][1:], infos["copilot_action"][1:]
        # HoAI: the copilot's action exactly when the pilot gives no input
        assert np.array_equal(episode.actions, np.where(pilot == 0, copilot, pilot))
        assert list(infos["source"][1:]) == ["copilot" if a == 0 else "pilot" for a in pilot]
        assert np.array_equal(np.argmax(infos["q_values"][1:], axis=1), copilot)
        assert infos["outcome"][-1] in ("crash", "success", "timeout") and set(infos["outcome"][:-1]) == {""}
        assert episode.terminations[-1] == (infos["outcome"][-1] != "timeout")
        for clock in ("wall_time", "lsl_time"):
            assert np.all(np.diff(infos[clock]) >= 0)
        assert abs((infos["wall_time"][-1] - infos["wall_time"][0]) - (infos["lsl_time"][-1] - infos["lsl_time"][0])) < 0.05


def test_the_recording_replays_exactly_in_the_recovered_env(study, monkeypatch):
    monkeypatch.setenv("MINARI_DATASETS_PATH", str(study))
    dataset = minari.load_dataset("S01/A0_5-v0")
    env = dataset.recover_environment()
    seeds = [m["seed"] for m in dataset.storage.get_episode_metadata(dataset.episode_indices)]
    for seed, episode in zip(seeds, dataset.iterate_episodes()):
        obs, _ = env.reset(seed=seed)
        replayed = [obs] + [env.step(int(a))[0] for a in episode.actions]
        np.testing.assert_array_equal(np.array(replayed), episode.observations)


def test_blendbench_reads_its_recording_back_as_episodes(study):
    metadata, episodes = read_dataset(study / "S01" / "BL1-v0")
    assert metadata["blendbench"]["trial"]["name"] == "BL1" and len(episodes) == 2
    for rec in episodes:
        ep = rec.episode
        assert np.array_equal(ep.executed_actions, ep.pilot_actions)  # BL: the pilot alone
        assert len(rec.lsl_time) == ep.steps + 1 and ep.outcome in ("crash", "success", "timeout")


def digest(folder):
    return hashlib.sha256(b"".join(p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file())).hexdigest()


def test_an_interrupted_session_resumes_at_the_first_unfinished_trial_and_keeps_what_was_recorded(tmp_path):
    cfg = study_config("participant=S02", "confirm_start=true")

    def stop_at_hoai(prompt):
        if "HoAI" in prompt and "press Enter" in prompt:
            raise KeyboardInterrupt
        return answers()(prompt)

    with pytest.raises(BlendbenchError, match="stopped during trial HoAI.*resumes at HoAI"):
        run_session(cfg, tmp_path, LinearCopilot(), ask=stop_at_hoai)
    folder = tmp_path / "S02"
    assert sorted(p.name for p in folder.glob("*-v0")) == ["BL1-v0", "training-v0"]
    before = digest(folder / "BL1-v0")
    asked = []
    run_session(cfg, tmp_path, LinearCopilot(), ask=lambda p: asked.append(p) or answers()(p))
    assert digest(folder / "BL1-v0") == before
    assert "HoAI" in asked[0] and not any("BL1" in p for p in asked)
    assert json.loads((folder / "state.json").read_text())["completed"][-1] == "AI"
    assert len(json.loads((folder / "state.json").read_text())["sessions"]) == 2


def test_a_session_stopped_during_the_tlx_asks_only_the_tlx_next_time(tmp_path):
    cfg = study_config("participant=S03")

    def stop_in_bl1_tlx(prompt):
        if "Frustration" in prompt:
            raise KeyboardInterrupt
        return "50"

    with pytest.raises(BlendbenchError, match="stopped during trial BL1"):
        run_session(cfg, tmp_path, LinearCopilot(), ask=stop_in_bl1_tlx)
    bl1 = tmp_path / "S03" / "BL1-v0"
    assert (bl1 / "data").is_dir() and not (bl1 / "tlx.json").exists()
    before = digest(bl1 / "data")
    run_session(cfg, tmp_path, LinearCopilot(), ask=answers(rating=20))
    assert digest(bl1 / "data") == before
    assert json.loads((bl1 / "tlx.json").read_text())["raw"] == 20.0


def test_a_resumed_session_must_keep_the_plan_and_leftovers_of_a_cut_write_are_removed(tmp_path):
    run_session(study_config("participant=S04", "episodes=1", "training_episodes=1"), tmp_path, LinearCopilot(), ask=answers())
    with pytest.raises(BlendbenchError, match="started with another plan"):
        run_session(study_config("participant=S04", "episodes=3"), tmp_path, LinearCopilot(), ask=answers())
    (tmp_path / "S04" / ".partial" / "S04").mkdir(parents=True)
    run_session(study_config("participant=S04", "episodes=1", "training_episodes=1"), tmp_path, LinearCopilot(), ask=answers())
    assert not (tmp_path / "S04" / ".partial").exists()


def test_source_may_only_be_forced_to_simulated(tmp_path):
    with pytest.raises(BlendbenchError, match="source='human' is not allowed"):
        run_session(study_config("participant=S05", "source=human"), tmp_path, LinearCopilot(), ask=answers())


def test_participants_meet_the_same_episodes_but_a_simulated_pilot_acts_as_a_different_person(tmp_path):
    for participant in ["S01", "S02"]:
        run_session(study_config(f"participant={participant}", "episodes=1", "training_episodes=1"), tmp_path, LinearCopilot(), ask=answers())
    (_, [one]), (_, [two]) = read_dataset(tmp_path / "S01" / "BL1-v0"), read_dataset(tmp_path / "S02" / "BL1-v0")
    assert one.episode.seed == two.episode.seed and np.array_equal(one.episode.states[0], two.episode.states[0])
    assert one.episode.terrain.tolist() == two.episode.terrain.tolist()
    assert not np.array_equal(one.episode.pilot_actions[:50], two.episode.pilot_actions[:50])
