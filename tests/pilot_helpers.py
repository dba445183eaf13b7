"""Flying a pilot alone on a task's lander, for the pilot tests."""

import collections

from blendbench.envs.landers import make_lander


def fly(task, pilot, seeds):
    """The outcomes of `pilot` flying the episodes `seeds` of `task` alone: pad (on the pad), success, crash, timeout."""
    env, outcomes = make_lander(task), collections.Counter()
    for seed in seeds:
        obs, _ = env.reset(seed=seed)
        pilot.start_episode(seed)
        while True:
            obs, _, terminated, truncated, info = env.step(pilot.act(obs))
            if terminated or truncated:
                break
        outcomes["pad" if info["on_pad"] else info["outcome"]] += 1
    return outcomes
