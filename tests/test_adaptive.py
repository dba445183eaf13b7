"""Adaptive β: the performance and workload signals move it the right way; a live LSL stream drives it."""

import subprocess
import sys
import time
import uuid
from pathlib import Path

import numpy as np
import pytest

from blendbench.arbitrators import make_arbitrator
from blendbench.arbitrators.adaptive import performance_step
from blendbench.envs.shared_control import SharedLunarLander
from blendbench.errors import BlendbenchError


def fed(rewards, inputs=1, **params):
    """An adaptive arbitrator after one observed step per reward (the pilot's action `inputs` every step)."""
    adaptive = make_arbitrator({"name": "adaptive", **params})
    adaptive.start_episode(0)
    betas = []
    for r in rewards:
        adaptive.observe(inputs, r, {})
        betas.append(adaptive.beta)
    return adaptive, np.array(betas)


def test_the_performance_step_is_bounded_and_signed():
    assert performance_step(0.5, -30.0, 0.01, 10.0, 0.1, 0.9) > 0.5 > performance_step(0.5, 30.0, 0.01, 10.0, 0.1, 0.9)
    assert performance_step(0.9, -1e9, 1.0, 10.0, 0.1, 0.9) == 0.9 and performance_step(0.1, 1e9, 1.0, 10.0, 0.1, 0.9) == 0.1


def test_falling_progress_raises_beta_and_rising_progress_lowers_it():
    _, falling = fed([-1.0] * 200)
    _, rising = fed([1.0] * 200)
    assert falling[-1] > 0.8 and np.all(np.diff(falling) >= 0)
    assert rising[-1] < 0.4 and np.all(np.diff(rising) <= 0)
    _, turning = fed([-1.0] * 100 + [2.0] * 300)  # the team recovers: the copilot's share is given back
    assert turning[99] > turning[0] and turning[-1] < turning[99]


def test_a_busier_pilot_gets_more_help():
    _, busy = fed([0.0] * 60, inputs=3)  # an input every step (W = 1)
    _, idle = fed([0.0] * 60, inputs=0)  # "no input" every step (W = 0)
    assert busy[-1] == pytest.approx(0.5 + 0.15) and idle[-1] == pytest.approx(0.5 - 0.15)


def test_a_signal_nobody_bound_is_refused_by_the_core():
    env = SharedLunarLander(make_arbitrator({"name": "adaptive", "workload": "HR"}))
    env.reset(seed=0)
    with pytest.raises(BlendbenchError, match="reads the live signal 'HR', which nothing bound"):
        env.step({"pilot": 1, "copilot": 1})
    with pytest.raises(BlendbenchError, match="workload_range"):
        make_arbitrator({"name": "adaptive", "workload_range": [1, 0]})


def test_the_physio_sim_stream_drives_beta_through_the_core():
    pytest.importorskip("pylsl")
    from blendbench.study.live_signal import LiveSignal

    name = f"bb-adaptive-{uuid.uuid4().hex[:8]}"
    sim = subprocess.Popen([str(Path(sys.executable).parent / "blendbench-physio-sim"), "--name", name, "--rate", "100", "--seconds", "20"],
                           stdout=subprocess.DEVNULL)
    try:
        signal = LiveSignal({"name": name}, "HR")
        adaptive = make_arbitrator({"name": "adaptive", "workload": "HR", "workload_range": [60, 100], "rate": 0.0})
        env = SharedLunarLander(adaptive)
        env.core.bind_signal("HR", signal.latest)
        env.reset(seed=0)
        seen = set()
        for _ in range(1000):  # at most ~10 s: steps until a few samples came through
            _, _, terms, truncs, _ = env.step({"pilot": 1, "copilot": 1})
            seen.add(adaptive.signal_value)
            if len(seen - {None}) > 3:
                break
            if terms["pilot"] or truncs["pilot"]:
                env.reset(seed=0)
            time.sleep(0.01)
        hr = adaptive.signal_value
        assert hr is not None and 40 < hr < 120  # a heart rate arrived through the core
        assert adaptive.beta == pytest.approx(min(max(0.5 + 0.3 * (min(max((hr - 60) / 40, 0), 1) - 0.5), 0.1), 0.9))
        signal.close()
    finally:
        sim.terminate()
        sim.wait(10)
