"""The batched recorder (`LaneRecorder`) gives the one-at-a-time recorder's episodes, also past its capacity."""

import numpy as np

from blendbench.arbitrators import make_arbitrator
from blendbench.arbitrators.base import SOURCES
from blendbench.envs.shared_control import PILOT, SharedLunarLander
from blendbench.evaluation.episode import EpisodeRecorder
from blendbench.evaluation.recording import LaneRecorder


def test_lane_recorder_equals_episode_recorder_past_its_capacity():
    env = SharedLunarLander(make_arbitrator({"name": "abeta", "beta": 0.5}))
    first = env.reset(seed=4)[0][PILOT]
    rng = np.random.default_rng(0)
    lanes = LaneRecorder(3, len(first), continuous=False, capacity=4)
    singles = [EpisodeRecorder(lane, first) for lane in range(3)]
    for lane in range(3):
        lanes.start(lane, lane, first)
    for step in range(11):
        stepped = [0, 2] if step % 3 else [0, 1, 2]  # lane 1 skips steps, as an ended lane does
        a = rng.integers(0, 6, (3, len(stepped)))
        sources = [SOURCES[i] for i in rng.integers(0, 3, len(stepped))]
        rewards, q, states = rng.normal(size=len(stepped)).tolist(), rng.normal(size=(len(stepped), 6)), rng.normal(size=(len(stepped), len(first))).astype(np.float32)
        lanes.record(stepped, a[0], a[1], a[2].tolist(), sources, rewards, q, states)
        for j, lane in enumerate(stepped):
            singles[lane].record(int(a[0, j]), int(a[1, j]), int(a[2, j]), sources[j], rewards[j], q[j], states[j])
    info = {"outcome": "crash", "on_pad": False}
    for lane in range(3):
        want, got = singles[lane].finish(env, info), lanes.finish(lane, env, info)
        assert want.steps == got.steps == (11 if lane != 1 else 4)
        for name in ("states", "pilot_actions", "copilot_actions", "executed_actions", "sources", "rewards", "q_values"):
            w, g = getattr(want, name), getattr(got, name)
            assert w.dtype == g.dtype and np.array_equal(w, g), name
