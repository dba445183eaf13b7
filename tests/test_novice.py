"""The novice pilot: its rules, and as poor as the paper's people on held-out seeds (the shipped, fitted YAML)."""

from pathlib import Path

import numpy as np
import pytest
from omegaconf import OmegaConf

from blendbench.pilots.calibration import PAPER_BL1, distance, fly_alone, within_band
from blendbench.errors import BlendbenchError
from blendbench.pilots import make_pilot
from blendbench.seeding import episode_seeds

SHIPPED = OmegaConf.to_container(OmegaConf.load(Path(__file__).resolve().parents[1] / "conf" / "pilot" / "novice.yaml"))


def test_the_shipped_novice_crashes_like_bl1_on_held_out_seeds():
    rates = fly_alone(SHIPPED, episode_seeds(0, 300))  # the CLI's seeds for seed=0; calibration flew seed 7's
    assert abs(rates["crash_rate"] - PAPER_BL1["crash_rate"]) <= 0.05
    assert rates["success_rate"] <= 0.06 and rates["pad_rate"] <= 0.06


def test_it_acts_on_what_it_saw_and_holds_its_keys():
    still = make_pilot({"name": "novice", "reaction_delay": 3, "persistence": 0.0, "motor_noise": 0.0, "main_threshold": -0.5})
    still.start_episode(0)
    left, right = np.zeros(9, dtype=np.float32), np.zeros(9, dtype=np.float32)
    left[0], right[0] = -0.9, 0.9  # far left of the pad, far right: the optimal pilot steers differently
    optimal = make_pilot("optimal")
    assert optimal.act(left) != optimal.act(right)
    seen = [still.act(left) for _ in range(4)] + [still.act(right) for _ in range(4)]
    assert seen[:7] == [optimal.act(left)] * 7 and seen[7] == optimal.act(right)  # three steps late
    holder = make_pilot({"name": "novice", "reaction_delay": 0, "persistence": 1.0, "motor_noise": 0.0})
    holder.start_episode(0)
    first = holder.act(left)
    assert all(holder.act(right) == first for _ in range(10))
    with pytest.raises(BlendbenchError, match="reaction_delay=-1 is not allowed"):
        make_pilot({"name": "novice", "reaction_delay": -1})


def test_the_distance_and_band_put_the_rates_first():
    near = {"crash_rate": 0.93, "success_rate": 0.04, "pad_rate": 0.03, "reward": -120.0}
    assert within_band(near, PAPER_BL1) and not within_band({**near, "crash_rate": 0.99}, PAPER_BL1)
    assert distance(PAPER_BL1, PAPER_BL1) == 0.0 < distance(near, PAPER_BL1)
