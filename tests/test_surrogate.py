"""IDA's surrogate pilot: the Markov switch's statistics and its two corruptions (the CLI: tests/test_future_work_cli.py)."""

import numpy as np
import pytest

from blendbench.pilots import make_pilot
from blendbench.errors import BlendbenchError

STATE = np.array([0.1, 1.0, 0.0, -0.2, 0.05, 0.0, 0.0, 0.0, -0.4], dtype=np.float32)


def corrupted_flags(pilot, steps):
    flags, actions = [], []
    for _ in range(steps):
        actions.append(pilot.act(STATE))
        flags.append(pilot.corrupted)
    return np.array(flags), np.array(actions)


def test_the_switch_turns_on_and_off_at_its_rates_and_is_on_half_the_time():
    pilot = make_pilot({"name": "surrogate", "base": "optimal", "corruption": "noise"})
    pilot.start_episode(0)
    flags, _ = corrupted_flags(pilot, 40_000)
    was_off, was_on = ~flags[:-1], flags[:-1]
    assert abs((flags[1:] & was_off).sum() / was_off.sum() - 0.1) < 0.01  # off -> on
    assert abs((~flags[1:] & was_on).sum() / was_on.sum() - 0.1) < 0.01  # on -> off
    assert abs(flags.mean() - 0.5) < 0.05


def test_noise_is_uniform_while_on_and_the_base_pilot_while_off():
    pilot = make_pilot({"name": "surrogate", "base": "optimal", "corruption": "noise"})
    pilot.start_episode(1)
    flags, actions = corrupted_flags(pilot, 30_000)
    optimal = make_pilot("optimal").act(STATE)
    assert (actions[~flags] == optimal).all()
    counts = np.bincount(actions[flags], minlength=6) / flags.sum()
    assert np.allclose(counts, 1 / 6, atol=0.02)


def test_lag_repeats_the_last_proposal_while_on():
    pilot = make_pilot({"name": "surrogate", "base": "optimal", "corruption": "lag", "restore_prob": 0.0, "corruption_prob": 1.0})
    pilot.start_episode(2)
    first = pilot.act(STATE)  # the switch is on from step 1, and nothing came before: the base pilot's
    moved = STATE.copy()
    moved[0] = -0.9  # the base pilot would steer the other way now
    assert first == make_pilot("optimal").act(STATE) and make_pilot("optimal").act(moved) != first
    assert all(pilot.act(moved) == first for _ in range(20))


def test_seeded_and_bad_corruption_is_one_line():
    a, b = (make_pilot({"name": "surrogate", "base": "optimal"}) for _ in range(2))
    a.start_episode(5), b.start_episode(5)
    assert np.array_equal(corrupted_flags(a, 500)[1], corrupted_flags(b, 500)[1])
    with pytest.raises(BlendbenchError, match="corruption='drift' is not allowed"):
        make_pilot({"name": "surrogate", "base": "optimal", "corruption": "drift"})
