"""Registers every task's lander with gymnasium and its shared-control env with PettingZoo (`tasks.py`)."""

import gymnasium
import pettingzoo

from blendbench.tasks import PAD, TASKS

LANDER_ID = TASKS["lunarlander"].lander_id
SHARED_ID = TASKS["lunarlander"].shared_id


def register_envs() -> None:
    """Make every task's ids known to `gymnasium.make` and `pettingzoo.make("parallel", ...)` (idempotent)."""
    for task in TASKS.values():
        lander = "lunar_lander:BlendLunarLander" if task.goal == PAD else "lunar_reacher:BlendLunarReacher"
        if task.lander_id not in gymnasium.registry:
            gymnasium.register(id=task.lander_id, entry_point=f"blendbench.envs.{lander}", kwargs={"continuous": task.continuous})
        if task.shared_id not in pettingzoo.parallel_registry:
            pettingzoo.register("parallel", task.shared_id, entry_point="blendbench.envs.shared_control:SharedLunarLander", kwargs={"task": task.name})
