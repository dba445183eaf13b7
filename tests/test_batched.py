"""Batched evaluation gives the same episodes as flying them one at a time."""

from types import SimpleNamespace

import numpy as np
import pytest
from gymnasium.envs.box2d.lunar_lander import heuristic

from blendbench.arbitrators import make_arbitrator
from blendbench.copilots.ddqn.copilot import Copilot
from blendbench.envs.shared_control import SharedLunarLander
from blendbench.evaluation.batched import run_episodes_batched
from blendbench.evaluation.episode import run_episode
from blendbench.evaluation.metrics import summarize_episodes
from blendbench.pilots import make_pilot
from blendbench.pilots.optimal import heuristic_command
from blendbench.seeding import episode_seeds

COPILOT = Copilot.load(None)
CONDITIONS = [
    ({"name": "abeta", "beta": 0.5}, {"name": "laggy", "base": "optimal"}),
    ({"name": "qblend", "alpha": 0.4}, {"name": "noisy", "base": "optimal"}),
    ({"name": "hoai"}, {"name": "sensor"}),
    ({"name": "bl"}, {"name": "optimal"}),
    ({"name": "ai"}, {"name": "noop"}),
    ({"name": "ida"}, {"name": "surrogate", "base": "optimal", "corruption": "noise"}),
    ({"name": "adaptive"}, {"name": "novice"}),
    ({"name": "abeta", "beta": 0.3}, {"name": "surrogate", "base": "optimal", "corruption": "lag"}),
]


@pytest.mark.parametrize("lanes", [5, 16])
@pytest.mark.parametrize("arbitrator,pilot", CONDITIONS, ids=[f"{a['name']}-{p['name']}-{p.get('corruption', '')}" for a, p in CONDITIONS])
def test_batched_equals_one_at_a_time(arbitrator, pilot, lanes):
    seeds = episode_seeds(3, 20)
    env, one_pilot = SharedLunarLander(make_arbitrator(arbitrator)), make_pilot(pilot)
    single = [run_episode(env, one_pilot, COPILOT, s) for s in seeds]
    batch = run_episodes_batched(lambda: SharedLunarLander(make_arbitrator(arbitrator)), lambda: make_pilot(pilot), COPILOT, seeds, lanes=lanes)
    for a, b in zip(single, batch):
        assert a.seed == b.seed and a.outcome == b.outcome and a.on_pad == b.on_pad
        for field in ["pilot_actions", "copilot_actions", "executed_actions", "sources", "rewards", "states"]:
            assert np.array_equal(getattr(a, field), getattr(b, field)), field
        np.testing.assert_allclose(a.q_values, b.q_values, rtol=1e-6)  # stored as float32
    assert summarize_episodes(single, 0, 200) == summarize_episodes(batch, 0, 200)


def test_optimal_pilot_is_gymnasiums_heuristic_one_by_one_and_batched():
    rng = np.random.default_rng(0)
    states = rng.uniform(-1.5, 1.5, size=(5000, 9)).astype(np.float32)
    states[:, 6:8] = rng.integers(0, 2, size=(5000, 2))
    continuous = SimpleNamespace(unwrapped=SimpleNamespace(continuous=True))
    for s in states[:500]:
        x = np.array(s[:8], dtype=np.float64)
        x[0] -= s[8]
        assert heuristic_command(*x.tolist()) == tuple(heuristic(continuous, x))  # the same doubles
    pilots = [make_pilot("optimal") for _ in range(5000)]
    assert np.array_equal(type(pilots[0]).act_batch(pilots, states), [p.act(s) for p, s in zip(pilots, states)])


@pytest.mark.parametrize("name", ["bl", "ai", "hoai", "abeta", "qblend", "adaptive"])
def test_vectorised_arbitration_equals_deciding_one_by_one(name):
    rng = np.random.default_rng(1)
    a_h, a_r, q = rng.integers(0, 6, 400), rng.integers(0, 6, 400), rng.normal(size=(400, 6))
    many, one = [make_arbitrator(name) for _ in range(400)], [make_arbitrator(name) for _ in range(400)]
    for i, (x, y) in enumerate(zip(many, one)):
        x.start_episode(i), y.start_episode(i)
    actions, sources = type(many[0]).decide_batch(many, a_h, a_r, q)
    expected = [y.decide(int(h), int(r), qq) for y, h, r, qq in zip(one, a_h, a_r, q)]
    assert actions.tolist() == [d.action for d in expected] and list(sources) == [d.source for d in expected]


def test_batched_reports_episodes_in_seed_order():
    seeds = episode_seeds(0, 9)
    seen = []
    run_episodes_batched(lambda: SharedLunarLander(make_arbitrator("ai")), lambda: make_pilot("noop"), COPILOT, seeds, lanes=4,
                         on_episode=lambda ep: seen.append(ep.seed))
    assert seen == seeds
