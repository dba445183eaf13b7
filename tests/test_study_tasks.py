"""The study on the other tasks: a session on the reacher, and a continuous trial's recording, read back with Minari."""

import math

import minari
import numpy as np
import pytest

from blendbench.envs.lunar_reacher import BlendLunarReacher
from blendbench.evaluation.condition import Condition, evaluate
from blendbench.errors import BlendbenchError
from blendbench.pilots import Pilot, make_pilot
from blendbench.pilots.base import register_pilot
from blendbench.study.recorded_pilot import RecordedPilot
from blendbench.study.recording import RecordedEpisode, read_dataset, write_dataset
from blendbench.study.session import run_session
from test_study_support import NO_PAUSES, LinearCopilot, answers, study_config


@pytest.fixture(scope="module")
def reacher_study(tmp_path_factory):
    """One participant's session on env=lunarreacher (a no-input simulated pilot: the copilot's Q-values decide)."""
    root = tmp_path_factory.mktemp("reacher-study")
    run_session(study_config("participant=S01", "env=lunarreacher", "pilot=noop"), root, LinearCopilot(), ask=answers(rating=40))
    return root


def test_a_reacher_session_records_its_ten_values_and_the_reacher(reacher_study, monkeypatch):
    monkeypatch.setenv("MINARI_DATASETS_PATH", str(reacher_study))
    dataset = minari.load_dataset("S01/A0_5-v0")
    assert dataset.storage.metadata["blendbench"]["env"]["name"] == "lunarreacher"
    env = dataset.recover_environment()
    assert isinstance(env.unwrapped, BlendLunarReacher)
    seeds = [m["seed"] for m in dataset.storage.get_episode_metadata(dataset.episode_indices)]
    for seed, episode in zip(seeds, dataset.iterate_episodes()):
        assert episode.observations.shape == (len(episode.actions) + 1, 10)
        obs, _ = env.reset(seed=seed)
        replayed = [obs] + [env.step(int(a))[0] for a in episode.actions]
        np.testing.assert_array_equal(np.array(replayed), episode.observations)


def test_a_reacher_trial_reads_back_as_reacher_episodes(reacher_study):
    _, episodes = read_dataset(reacher_study / "S01" / "HoAI-v0")
    for rec in episodes:
        ep = rec.episode
        assert ep.task == "lunarreacher" and all(math.isnan(b) for b in ep.pad_bounds) and not ep.on_pad
        assert ep.states.shape == (ep.steps + 1, 10) and ep.q_values.shape == (ep.steps, 6)


@register_pilot("test_study_commands")
class CommandPilot(Pilot):
    """A seeded random continuous pilot: uniform [main, lateral] commands, float32 values (as an Episode keeps them, so they replay exactly)."""

    tasks = ("lunarlander_continuous",)

    @classmethod
    def act_batch(cls, pilots, observations):
        return np.array([p.rng.uniform(-1.0, 1.0, 2).astype(np.float32) for p in pilots], dtype=np.float64)


class CommandCopilot:
    view = "paper"
    name = "zero_commands"
    continuous = True

    def propose_batch(self, observations):
        return np.zeros((len(observations), 2)), None


def test_a_continuous_trial_writes_and_reads_back_its_commands_and_replays(tmp_path, monkeypatch):
    env = {"name": "lunarlander_continuous", "max_steps": 200}
    result = evaluate(Condition(env, {"name": "test_study_commands"}, {"name": "abeta", "beta": 0.5}, episodes=2, bootstrap=10), CommandCopilot())
    recorded = [RecordedEpisode(ep, np.arange(ep.steps + 1.0), np.arange(ep.steps + 1.0)) for ep in result.episode_log]
    record = {"participant": "S09", "position": 0, "env": env, "pilot": {"name": "test_study_commands"}, "copilot": {"name": "zero_commands"},
              "trial": {"name": "A0.5", "arbitrator": {"name": "abeta", "beta": 0.5}, "seed": 0, "index": 0, "human": True}}  # as a session writes it
    path = write_dataset(tmp_path, "S09/A0_5-v0", recorded, env, record, "simulated", "test")
    _, back = read_dataset(path)
    for flown, rec in zip(result.episode_log, back):
        ep = rec.episode
        assert ep.task == "lunarlander_continuous" and ep.executed_actions.shape == (ep.steps, 2) and ep.q_values.shape == (ep.steps, 0)
        for name in ("pilot_actions", "copilot_actions", "executed_actions", "states", "rewards"):
            np.testing.assert_array_equal(getattr(ep, name), getattr(flown, name), err_msg=name)
    monkeypatch.setenv("MINARI_DATASETS_PATH", str(tmp_path))
    dataset = minari.load_dataset("S09/A0_5-v0")
    lander = dataset.recover_environment()
    for flown, episode in zip(result.episode_log, dataset.iterate_episodes()):
        obs, _ = lander.reset(seed=flown.seed)
        replayed = [obs] + [lander.step(a)[0] for a in episode.actions]
        np.testing.assert_array_equal(np.array(replayed), episode.observations)
    replay = make_pilot({"name": "recorded", "dataset": str(path)}, "lunarlander_continuous")
    replay.start_episode(np.random.SeedSequence(result.episode_log[0].seed))
    commands = RecordedPilot.act_batch([replay], np.zeros((1, 9)))
    assert commands.dtype == np.float64 and commands.shape == (1, 2)
    np.testing.assert_array_equal(commands[0], result.episode_log[0].pilot_actions[0])
    with pytest.raises(BlendbenchError, match="flew env=lunarlander_continuous: replay it with env=lunarlander_continuous, not env=lunarlander"):
        make_pilot({"name": "recorded", "dataset": str(path)}, "lunarlander")


def test_a_keyboard_session_flies_the_reacher(tmp_path, monkeypatch):
    """The keyboard pilot's window on env=lunarreacher (no key held: a script, so `simulated`), each trial recorded."""
    cfg = study_config("participant=K02", "env=lunarreacher", "pilot=keyboard", "source=simulated", "episodes=1",
                       "training_episodes=1", "env.max_steps=12", *NO_PAUSES)
    run_session(cfg, tmp_path, LinearCopilot(), ask=answers())
    monkeypatch.setenv("MINARI_DATASETS_PATH", str(tmp_path))
    [episode] = minari.load_dataset("K02/BL1-v0").iterate_episodes()
    assert episode.observations.shape == (13, 10) and set(episode.infos["pilot_action"][1:]) == {0}
