"""The simulated pilots of Reddy et al., flown in the real env."""


import numpy as np
import pytest

from blendbench.errors import BlendbenchError
from blendbench.pilots import Pilot, make_pilot, pilot_registry
from pilot_helpers import fly


def test_registry_lists_the_simulated_pilots():
    assert {"optimal", "noisy", "laggy", "noop", "sensor"} <= set(pilot_registry.names())


def test_optimal_pilot_lands_on_the_pad_in_most_episodes():
    outcomes = fly("lunarlander", make_pilot("optimal"), range(100, 160))
    assert outcomes["pad"] >= 54, outcomes  # 90%; 197 of 200 over seeds 100-299


def test_laggy_and_noisy_pilots_are_worse_than_optimal_but_seeded():
    laggy = make_pilot({"name": "laggy", "base": "optimal", "lag_prob": 0.8})
    noisy = make_pilot({"name": "noisy", "base": "optimal", "noise_prob": 0.15})
    optimal = fly("lunarlander", make_pilot("optimal"), range(30))["pad"]
    assert fly("lunarlander", laggy, range(30))["pad"] < optimal
    assert fly("lunarlander", noisy, range(30))["pad"] < optimal
    assert fly("lunarlander", laggy, range(10)) == fly("lunarlander", make_pilot({"name": "laggy", "base": "optimal"}), range(10))


def test_laggy_repeats_its_previous_action_at_the_lag_rate():
    class Counting(Pilot):
        def __init__(self):
            super().__init__()
            self.calls = 0

        def act(self, obs):
            self.calls += 1
            return self.calls % 6

    base = Counting()
    laggy = make_pilot({"name": "laggy", "base": "optimal", "lag_prob": 0.8})
    laggy.base = base
    laggy.start_episode(0)
    for _ in range(10_000):
        laggy.act(np.zeros(9))
    assert base.calls / 10_000 == pytest.approx(0.2, abs=0.015)


def test_noisy_corrupts_main_and_steering_independently():
    noisy = make_pilot({"name": "noisy", "base": "noop", "noise_prob": 0.15})
    noisy.reset(0)
    actions = np.array([noisy.act(np.zeros(9)) for _ in range(20_000)])
    main_flipped, steer_changed = actions // 3 == 1, actions % 3 != 0
    assert main_flipped.mean() == pytest.approx(0.15, abs=0.01)
    assert steer_changed.mean() == pytest.approx(0.15, abs=0.01)
    assert (actions != 0).mean() == pytest.approx(1 - 0.85**2, abs=0.015)


def test_sensor_steers_towards_the_pad_and_never_fires_the_main_engine():
    sensor = make_pilot("sensor")
    obs = np.zeros(9, dtype=np.float32)
    obs[0], obs[8] = 0.5, -0.4
    assert sensor.act(obs) == 1
    obs[0], obs[8] = -0.5, 0.4
    assert sensor.act(obs) == 2
    obs[0], obs[8] = 0.35, 0.4
    assert sensor.act(obs) == 0


def test_noop_gives_no_input():
    assert make_pilot("noop").act(np.ones(9)) == 0


def test_bad_pilot_configs_are_one_line_errors():
    with pytest.raises(BlendbenchError, match="unknown pilot 'nosuch': allowed are"):
        make_pilot("nosuch")
    with pytest.raises(BlendbenchError, match="lag_prob=2"):
        make_pilot({"name": "laggy", "base": "optimal", "lag_prob": 2})
