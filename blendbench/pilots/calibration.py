"""Fitting a simulated pilot's parameters to target solo rates (`blendbench-calibrate`).

The pilot flies alone (the `bl` arbitrator: its own actions, executed), on the
real env, for a fixed set of calibration episodes; a grid of parameter values is
searched in a fixed order, and the point closest to the target among those whose
three rates all lie within BAND (0.04) of theirs wins (none: the closest of all;
ties: the first). Distance: the sum over crash, success and on-pad rate of
((rate - target) / 0.05)^2 (0.05, the tolerance the novice is held to), plus
((reward - target) / 55.6)^2 (55.6, the sd of BL1's reward across the paper's
six people). The calibration episodes' seeds come from `seed`, which should not
be the seed of the check (`blendbench +arbitrator=bl pilot=novice seed=0`).
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from blendbench.arbitrators import make_arbitrator
from blendbench.envs.core import SharedControlCore
from blendbench.pilots import make_pilot
from blendbench.seeding import PILOT_STREAM, child_seed, episode_seeds

RATE_SCALE, REWARD_SCALE = 0.05, 55.6
BAND = 0.04  # the rates first: within 0.04 of the target, inside the 0.05 (crash) and 0.06 (success, pad) the novice is held to on held-out seeds
# the paper's Table I, BL1 (the six people alone, last 30 of 100 episodes)
PAPER_BL1 = {"crash_rate": 0.91, "success_rate": 0.02, "pad_rate": 0.02, "reward": -183.66}
# the novice's search grid: 0-0.02 s of delay beyond the held keys, keys held about 8-9 steps on average (0.87-0.89),
# few slips, and a main engine fired too early (-0.95: the throttle held); the optimal pilot's is -0.5.
# (Two coarser passes, over delays to 0.2 s, persistence 0.7-0.95, slips to 0.15 and thresholds -0.95 to 0.9,
# found every other region farther from BL1: longer delays or more slips crash every time, less persistence succeeds too often.)
NOVICE_GRID = {
    "reaction_delay": [0, 1],
    "persistence": [0.87, 0.88, 0.89],
    "motor_noise": [0.0, 0.01, 0.02],
    "main_threshold": [-0.95],
}
TINY_GRID = {"reaction_delay": [12], "persistence": [0.9], "motor_noise": [0.05], "main_threshold": [0.0, 0.5]}


@dataclass(frozen=True)
class Fit:
    params: dict
    rates: dict  # crash_rate, success_rate, pad_rate, reward of the winning point
    distance: float
    points: int  # grid points tried


def fly_alone(pilot_config: Mapping, seeds: Sequence[int], lanes: int = 25, throttle: float = 0.75) -> dict[str, float]:
    """The pilot's mean crash, success and on-pad rates and reward over the episodes of `seeds` (seeded as the CLI seeds them)."""
    lanes = min(lanes, len(seeds))
    core = SharedControlCore([make_arbitrator("bl") for _ in range(lanes)], throttle=throttle)
    pilots = [make_pilot(dict(pilot_config), core.task) for _ in range(lanes)]
    pending, active, totals, ended = list(seeds)[::-1], list(range(lanes)), [0.0] * lanes, []

    def start(lane: int) -> None:
        seed = pending.pop()
        core.reset(lane, seed)
        pilots[lane].start_episode(child_seed(seed, PILOT_STREAM))
        totals[lane] = 0.0

    for lane in active:
        start(lane)
    while active:
        actions = type(pilots[0]).act_batch([pilots[i] for i in active], core.states[active])
        out = core.step(actions, actions, None, active)
        for lane, reward, done, info in zip(list(active), out.rewards, np.logical_or(out.terminated, out.truncated), out.infos):
            totals[lane] += reward
            if done:
                ended.append((totals[lane], info["outcome"], info["on_pad"]))
                start(lane) if pending else active.remove(lane)
    return {"crash_rate": float(np.mean([o == "crash" for _, o, _ in ended])),
            "success_rate": float(np.mean([o == "success" for _, o, _ in ended])),
            "pad_rate": float(np.mean([p for _, _, p in ended])),
            "reward": float(np.mean([r for r, _, _ in ended]))}


def within_band(rates: Mapping[str, float], target: Mapping[str, float]) -> bool:
    """Whether every rate is within BAND of its target: the fit prefers such points, whatever their reward."""
    return all(abs(rates[k] - target[k]) <= BAND for k in ("crash_rate", "success_rate", "pad_rate"))


def distance(rates: Mapping[str, float], target: Mapping[str, float]) -> float:
    """How far `rates` are from `target` (module docstring)."""
    d = sum(((rates[k] - target[k]) / RATE_SCALE) ** 2 for k in ("crash_rate", "success_rate", "pad_rate"))
    return d + ((rates["reward"] - target["reward"]) / REWARD_SCALE) ** 2


def grid_search(pilot: str, grid: Mapping[str, list], target: Mapping[str, float], episodes: int, seed: int,
                throttle: float = 0.75, on_point=None) -> Fit:
    """The grid point whose solo rates over `episodes` calibration episodes are nearest `target`."""
    seeds = episode_seeds(seed, episodes)
    best, best_key = None, None
    points = [dict(zip(grid, values)) for values in itertools.product(*grid.values())]
    for params in points:
        rates = fly_alone({"name": pilot, **params}, seeds, throttle=throttle)
        d = distance(rates, target)
        if on_point is not None:
            on_point(params, rates, d)
        key = (not within_band(rates, target), d)
        if best is None or key < best_key:
            best, best_key = Fit(params, rates, d, len(points)), key
    return best
