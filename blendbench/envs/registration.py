"""Registers every task's lander with gymnasium and its shared-control env with PettingZoo (`tasks.py`)."""

import gymnasium
import pettingzoo

from blendbench.tasks import LANDER, TASKS

LANDER_ID = LANDER.lander_id
SHARED_ID = LANDER.shared_id


def register_envs() -> None:
    """Make the ids of every task known so far (the built-ins, and another package's once `get_task` has loaded it)
    known to `gymnasium.make` and `pettingzoo.make("parallel", ...)` (idempotent)."""
    for task in list(TASKS.values()):
        if task.lander_id not in gymnasium.registry:
            gymnasium.register(id=task.lander_id, entry_point=task.lander, kwargs={"continuous": task.continuous})
        if task.shared_id not in pettingzoo.parallel_registry:
            pettingzoo.register("parallel", task.shared_id, entry_point="blendbench.envs.shared_control:SharedLunarLander", kwargs={"task": task.name})
