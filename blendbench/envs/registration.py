"""Registers the lander with gymnasium and the shared-control env with PettingZoo."""

import gymnasium
import pettingzoo

LANDER_ID = "blendbench/LunarLander-v0"
SHARED_ID = "blendbench/SharedLunarLander-v0"


def register_envs() -> None:
    """Make both ids known to `gymnasium.make` and `pettingzoo.make("parallel", ...)` (idempotent)."""
    if LANDER_ID not in gymnasium.registry:
        gymnasium.register(id=LANDER_ID, entry_point="blendbench.envs.lunar_lander:BlendLunarLander")
    if SHARED_ID not in pettingzoo.parallel_registry:
        pettingzoo.register("parallel", SHARED_ID, entry_point="blendbench.envs.shared_control:SharedLunarLander")
