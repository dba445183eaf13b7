"""The modified Lunar Lander (gymnasium) and the shared-control PettingZoo env."""

from blendbench.envs.lunar_lander import N_ACTIONS, NO_INPUT, BlendLunarLander, split_action
from blendbench.envs.registration import LANDER_ID, SHARED_ID, register_envs

__all__ = ["N_ACTIONS", "NO_INPUT", "BlendLunarLander", "split_action", "LANDER_ID", "SHARED_ID", "register_envs"]

register_envs()
