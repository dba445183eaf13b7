"""Pilots on every task: the optimal pilot succeeds, the corruptions act on the task's actions, the settings follow the task."""


import numpy as np
import pygame
import pytest
from hydra import compose, initialize_config_module
from omegaconf import OmegaConf

from blendbench.errors import BlendbenchError
from blendbench.evaluation.condition import Condition
from blendbench.evaluation.identity import CopilotProvenance, identify
from blendbench.pilots import Pilot, make_pilot
from blendbench.pilots.keyboard import keys_action
from blendbench.tasks import TASKS
from pilot_helpers import fly

CONTINUOUS = [t for t in TASKS if TASKS[t].continuous]
# every simulated pilot that flies every task (the keyboard needs a window), with settings of each kind
EVERYWHERE = {
    "optimal": {"name": "optimal"},
    "noisy": {"name": "noisy", "base": "optimal", "noise": "uniform", "noise_prob": 0.5},
    "noisy_reddy": {"name": "noisy", "base": "optimal", "noise": "reddy", "noise_prob": 0.3},  # discrete tasks only
    "laggy": {"name": "laggy", "base": "optimal", "lag_prob": 0.7},
    "surrogate_noise": {"name": "surrogate", "base": "optimal", "corruption": "noise", "corruption_prob": 0.3},
    "surrogate_lag": {"name": "surrogate", "base": "optimal", "corruption": "lag", "corruption_prob": 0.3},
    "noop": {"name": "noop"},
}


@pytest.mark.parametrize("task", TASKS)
def test_the_optimal_pilot_reaches_the_goal_in_most_episodes(task):
    outcomes = fly(task, make_pilot("optimal", task), range(100, 160))
    goal = "pad" if "pad_rate" in TASKS[task].metrics else "success"  # on the pad where there is one
    assert outcomes[goal] >= 54, outcomes  # 90%; 197-200 of 200 over seeds 100-299 (OptimalPilot's docstring)


def test_the_continuous_landers_optimal_pilot_sends_the_shifted_command():
    pilot = make_pilot("optimal", "lunarlander_continuous")
    state = np.array([0.3, 0.8, -0.1, -0.2, 0.05, 0.01, 0.0, 0.0, -0.2])
    main, lateral = pilot.command(state.tolist())
    assert pilot.act(state).tolist() == [min(main + 0.5, 1.0), lateral]
    assert make_pilot({"name": "optimal", "main_threshold": 0.0}, "lunarlander_continuous").act(state).tolist() == [main, lateral]


@pytest.mark.parametrize("task, which", [(t, w) for t in TASKS for w in EVERYWHERE if not (w == "noisy_reddy" and TASKS[t].continuous)])
def test_a_batch_equals_one_pilot_at_a_time_with_the_tasks_actions(task, which):
    lanes, steps = 4, 40
    observations = np.random.default_rng(3).uniform(-1, 1, (steps, lanes, TASKS[task].obs_size)).astype(np.float32)
    one, many = [make_pilot(EVERYWHERE[which], task) for _ in range(lanes)], [make_pilot(EVERYWHERE[which], task) for _ in range(lanes)]
    for lane in range(lanes):
        one[lane].start_episode(lane)
        many[lane].start_episode(lane)
    for t in range(steps):
        batch = type(many[0]).act_batch(many, observations[t])
        singles = np.array([np.asarray(p.act(o)) for p, o in zip(one, observations[t])])
        np.testing.assert_array_equal(batch, singles)
        continuous = TASKS[task].continuous
        assert batch.dtype == (np.float64 if continuous else np.int64) and batch.shape == ((lanes, 2) if continuous else (lanes,))


def test_a_pilot_knows_its_task_and_so_does_the_pilot_it_corrupts():
    laggy = make_pilot({"name": "laggy", "base": {"name": "noisy", "base": "optimal", "noise": "uniform"}}, "lunarreacher")
    assert laggy.task.name == laggy.base.task.name == laggy.base.base.task.name == "lunarreacher"
    assert make_pilot("optimal").task.name == "lunarlander"


@pytest.mark.parametrize("task", TASKS)
def test_uniform_noise_is_a_uniform_random_action_of_the_tasks_space(task):
    noisy = make_pilot({"name": "noisy", "base": "noop", "noise": "uniform", "noise_prob": 0.3}, task)
    noisy.start_episode(0)
    obs = np.zeros(TASKS[task].obs_size)
    actions = np.array([noisy.act(obs) for _ in range(20_000)])
    if TASKS[task].continuous:
        drawn = actions[(actions != 0).any(axis=1)]
        assert len(drawn) / len(actions) == pytest.approx(0.3, abs=0.015)
        assert drawn.min() >= -1 and drawn.max() <= 1 and np.abs(drawn.mean(axis=0)).max() < 0.03
        assert drawn.var(axis=0) == pytest.approx([1 / 3, 1 / 3], abs=0.02)  # uniform on [-1, 1]
    else:
        counts = np.bincount(actions, minlength=6) / len(actions)
        assert counts[0] == pytest.approx(0.7 + 0.3 / 6, abs=0.015)
        assert counts[1:] == pytest.approx([0.05] * 5, abs=0.008)


class Distinct(Pilot):
    """A new command every step (call k: [k/1e6, -k/1e6]), so a repeat is a lag."""

    tasks = tuple(TASKS)

    def __init__(self):
        super().__init__()
        self.calls = 0

    def act(self, observation):
        self.calls += 1
        return np.array([self.calls / 1e6, -self.calls / 1e6])


@pytest.mark.parametrize("task", CONTINUOUS)
def test_laggy_repeats_its_previous_command_at_the_lag_rate(task):
    laggy = make_pilot({"name": "laggy", "base": "optimal", "lag_prob": 0.85}, task)
    laggy.base = Distinct()
    laggy.base.task = laggy.task
    laggy.start_episode(0)
    commands = np.array([laggy.act(np.zeros(TASKS[task].obs_size)) for _ in range(10_000)])
    repeated = (commands[1:] == commands[:-1]).all(axis=1)
    assert repeated.mean() == pytest.approx(0.85, abs=0.015) and laggy.base.calls == 10_000 - repeated.sum()


@pytest.mark.parametrize("task", CONTINUOUS)
def test_the_surrogate_corrupts_commands_with_noise_or_lag(task):
    obs = np.zeros(TASKS[task].obs_size)
    noise = make_pilot({"name": "surrogate", "base": "noop", "corruption": "noise"}, task)
    noise.start_episode(0)
    commands = np.array([noise.act(obs) for _ in range(20_000)])
    drawn = commands[(commands != 0).any(axis=1)]
    assert len(drawn) / len(commands) == pytest.approx(0.5, abs=0.05)  # about half the steps at 0.1 / 0.1
    assert drawn.var(axis=0) == pytest.approx([1 / 3, 1 / 3], abs=0.02)
    lag = make_pilot({"name": "surrogate", "base": "optimal", "corruption": "lag", "corruption_prob": 1.0, "restore_prob": 0.0}, task)
    lag.base = Distinct()
    lag.base.task = lag.task
    lag.start_episode(0)
    first = lag.act(obs)
    assert all(lag.act(obs).tolist() == first.tolist() for _ in range(20)) and first.tolist() == [1e-6, -1e-6]


@pytest.mark.parametrize("task", TASKS)
def test_noop_gives_the_tasks_no_input(task):
    action = make_pilot("noop", task).act(np.ones(TASKS[task].obs_size))
    assert np.asarray(action).tolist() == ([0.0, 0.0] if TASKS[task].continuous else 0)


def test_a_pilot_that_does_not_fly_the_task_is_one_line_naming_the_pilots_that_do():
    with pytest.raises(BlendbenchError) as err:
        make_pilot("sensor", "lunarreacher")
    message = str(err.value)
    assert "\n" not in message and message.startswith("pilot 'sensor' does not fly env=lunarreacher: the pilots that fly it are ")
    assert {"optimal", "noisy", "laggy", "surrogate", "noop", "keyboard"} <= set(message.split("are ")[1].split(", "))
    assert "sensor" not in message.split("are ")[1]
    with pytest.raises(BlendbenchError, match=r"^pilot 'trained' does not fly env=lunarlander_continuous: "):
        make_pilot({"name": "laggy", "base": "trained"}, "lunarlander_continuous")
    with pytest.raises(BlendbenchError, match=r"^noisy noise=reddy corrupts the 6 discrete actions: on env=lunarreacher_continuous use pilot.noise=uniform$"):
        make_pilot({"name": "noisy", "base": "optimal"}, "lunarreacher_continuous")


def test_keys_map_to_each_tasks_actions():
    up, left, right = pygame.K_UP, pygame.K_LEFT, pygame.K_RIGHT
    held = [[], [up], [left], [right], [up, left], [up, right], [left, right], [right, left], [pygame.K_a]]
    assert [keys_action(h) for h in held] == [0, 3, 1, 2, 4, 5, 2, 1, 0]
    commands = [keys_action(h, continuous=True).tolist() for h in held]
    assert commands == [[0, 0], [1, 0], [0, -1], [0, 1], [1, -1], [1, 1], [0, 1], [0, -1], [0, 0]]


def composed(*overrides):
    with initialize_config_module("blendbench.conf", version_base="1.3"):
        cfg = compose("config", overrides=list(overrides))
    return OmegaConf.to_container(cfg.env, resolve=True), OmegaConf.to_container(cfg.pilot, resolve=True)


def condition(env, pilot):
    return identify(Condition(env, pilot, {"name": "abeta", "beta": 0.5}), CopilotProvenance("paper", 0, "abc")).condition


@pytest.mark.parametrize("task, pilot, settings", [
    ("lunarlander", "laggy", {"lag_prob": 0.8}),
    ("lunarlander", "noisy", {"noise": "reddy", "noise_prob": 0.15}),
    ("lunarlander_continuous", "laggy", {"lag_prob": 0.85}),
    ("lunarlander_continuous", "noisy", {"noise": "uniform", "noise_prob": 0.3}),
    ("lunarreacher", "laggy", {"lag_prob": 0.85}),
    ("lunarreacher", "noisy", {"noise": "uniform", "noise_prob": 0.6}),
    ("lunarreacher_continuous", "laggy", {"lag_prob": 0.85}),
    ("lunarreacher_continuous", "noisy", {"noise": "uniform", "noise_prob": 0.6}),
])
def test_each_tasks_published_settings_are_its_defaults_and_no_setting_of_the_condition(task, pilot, settings):
    env, config = composed(f"env={task}", f"pilot={pilot}")
    assert {k: config[k] for k in settings} == settings
    assert condition(env, config) == f"arbitrator=abeta arbitrator.beta=0.5 copilot=paper env={task} pilot={pilot}"
    assert make_pilot(config, task).task.name == task


def test_the_landers_laggy_condition_is_unchanged_and_a_setting_given_wins():
    assert condition(*composed("pilot=laggy")) == "arbitrator=abeta arbitrator.beta=0.5 copilot=paper env=lunarlander pilot=laggy"
    env, config = composed("env=lunarlander_continuous", "pilot=laggy", "pilot.lag_prob=0.9")
    assert config["lag_prob"] == 0.9 and condition(env, config).endswith("env=lunarlander_continuous pilot=laggy pilot.lag_prob=0.9")
    env, config = composed("env=lunarlander_continuous", "pilot=laggy", "pilot.lag_prob=0.8")  # the lander's default is not this task's
    assert condition(env, config).endswith("pilot=laggy pilot.lag_prob=0.8")
