"""The env a copilot trains in: the flat variant, seen through the copilot's eyes, batched for torchrl."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from torchrl.envs import GymWrapper, RewardSum, TransformedEnv

from blendbench.envs.lunar_lander import NO_INPUT, BlendLunarLander
from blendbench.envs.observations import check_view, copilot_view, copilot_view_space
from blendbench.errors import BlendbenchError

TRAINABLE_VIEWS = ("paper",)  # Reddy's view needs a pilot in the loop, which this trainer does not run


class CopilotView(gym.Wrapper):
    """The lander as the copilot sees it: its observation view, and empty infos.

    The infos are dropped because they carry the pad's x (the goal the copilot
    must not see) and the outcome strings, which torchrl's vector-env info
    reader would try to store as tensors.
    """

    def __init__(self, env: gym.Env, view: str):
        super().__init__(env)
        self.view = view
        self.observation_space = copilot_view_space(view, env.observation_space)

    def reset(self, *, seed=None, options=None):
        obs, _ = self.env.reset(seed=seed, options=options)
        return self._view(obs), {}

    def step(self, action):
        obs, reward, terminated, truncated, _ = self.env.step(action)
        return self._view(obs), reward, terminated, truncated, {}

    def _view(self, obs: np.ndarray) -> np.ndarray:
        return copilot_view(self.view, obs, NO_INPUT)


def check_trainable_view(view: str) -> str:
    """`view` if this trainer can train a copilot for it, else a one-line error."""
    if check_view(view) not in TRAINABLE_VIEWS:
        raise BlendbenchError(f"training a copilot with observation '{view}' is not supported: allowed are {', '.join(TRAINABLE_VIEWS)}")
    return view


def make_training_env(view: str, num_envs: int, seed: int) -> TransformedEnv:
    """`num_envs` flat-variant landers in one process, as a torchrl env that sums episode returns.

    The batch has shape [num_envs]; the envs are reset with seeds seed, seed+1, ...
    and each continues its own RNG after that. Autoreset is SAME_STEP, the mode
    torchrl needs to see every episode's true last observation.
    """
    check_trainable_view(view)
    landers = gym.vector.SyncVectorEnv(
        [lambda: CopilotView(BlendLunarLander(flat=True), view)] * num_envs,
        autoreset_mode=gym.vector.AutoresetMode.SAME_STEP,
    )
    env = GymWrapper(landers, categorical_action_encoding=True)  # a TransformedEnv (torchrl's vector-env transform)
    env.append_transform(RewardSum())
    env.set_seed(seed)
    return env
