"""What an agent trains on: `num_envs` lanes of a shared-control core, stepped in lockstep, as one batched torchrl env.

`Lanes` is a torchrl `EnvBase` of batch size `num_envs` over a
`SharedControlCore`, so torchrl's `Collector` runs it and the arbitration
happens in the env, as in evaluation. The landers are stepped together in one
process rather than one subprocess each: a Box2D step (~20-35 µs) is far
cheaper than passing data between processes (reference/perf-baselines.md,
section 1). The first reset seeds lane i with `seed + i`; later resets
(torchrl's auto-reset of a done lane) continue that lane's own RNG.

Every algorithm's lanes have these keys, and add their own (`_reset_keys`, `_step_keys`):

| key | shape | what |
|---|---|---|
| `observation` | (N, size) float32 | what the agent sees (`envs/observations.py`'s `agent_views`) |
| `episode_return` | (N, 1) float64 | the episode's return so far: at a done step, the finished episode's |
| `reward`, `done`, `terminated` | (N, 1) | as torchrl has them; `done` is terminated or timed out |

The DDQN lanes are `ddqn/lanes.py`'s, the SAC lanes `sac/lanes.py`'s.
"""

from __future__ import annotations

import numpy as np
import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.data import Composite, Unbounded
from torchrl.envs import EnvBase

from blendbench.envs.core import CoreStep, SharedControlCore
from blendbench.envs.observations import agent_views, observation_size


class Lanes(EnvBase):
    """The lanes of `core`, seen through `view`; a subclass says what the core is given and what else each step reports."""

    def __init__(self, core: SharedControlCore, view: str, seed: int, specs: dict, action_spec):
        n = core.lanes
        super().__init__(batch_size=torch.Size([n]))
        self.core, self.view, self.seed = core, view, seed
        self.started = False
        self.returns = np.zeros(n)
        self.observation_spec = Composite(
            observation=Unbounded(shape=(n, observation_size(view, core.task))),
            episode_return=Unbounded(shape=(n, 1), dtype=torch.float64),
            **specs,
            shape=(n,),
        )
        self.action_spec = action_spec
        self.reward_spec = Unbounded(shape=(n, 1))

    @property
    def states(self) -> np.ndarray:
        """(N, d): the landers' full states (the pilot's observation, goal included)."""
        return self.core.states

    def _reset(self, tensordict: TensorDictBase | None, **kwargs) -> TensorDict:
        """Reset the lanes flagged by `_reset` (all without it: seeded the first time); the others report their current state."""
        everyone = np.arange(self.core.lanes)
        if not self.started:
            self.started, lanes = True, everyone
            seeds = [self.seed + int(i) for i in lanes]
        else:
            flagged = tensordict is not None and "_reset" in tensordict.keys()
            lanes = np.flatnonzero(tensordict["_reset"].reshape(-1).numpy()) if flagged else everyone
            seeds = [None] * len(lanes)
        for i, seed in zip(lanes.tolist(), seeds):
            self.core.reset(i, seed)
        self.returns[lanes] = 0.0
        keys = self._reset_keys(lanes)
        not_done = torch.zeros(self.core.lanes, 1, dtype=torch.bool)
        return self._output(self.states, not_done, not_done, keys)

    def _step(self, tensordict: TensorDictBase) -> TensorDict:
        """The core arbitrates and steps every lane."""
        out = self.core.step(*self._core_arguments(tensordict))
        rewards, terminated = np.array(out.rewards), np.array(out.terminated)
        done = terminated | np.array(out.truncated)
        keys = self._step_keys(out)
        self.returns += rewards
        result = self._output(out.observations, torch.from_numpy(done).unsqueeze(-1), torch.from_numpy(terminated).unsqueeze(-1), keys)
        result["reward"] = torch.from_numpy(rewards).float().unsqueeze(-1)
        return result

    def _set_seed(self, seed: int | None) -> None:
        """The lanes are seeded at construction (`seed`); torchrl's seed is not used."""

    def _output(self, states: np.ndarray, done: torch.Tensor, terminated: torch.Tensor, keys: dict) -> TensorDict:
        return TensorDict(
            {
                "observation": torch.from_numpy(agent_views(self.view, states, self._pilot_actions())),
                "episode_return": torch.from_numpy(self.returns.copy()).unsqueeze(-1),
                **keys,
                "done": done,
                "terminated": terminated,
            },
            batch_size=self.batch_size,
        )

    def _pilot_actions(self) -> np.ndarray | None:
        """The pilots' actions that Reddy's view shows (none here: no pilot in the loop)."""
        return None

    def _reset_keys(self, lanes: np.ndarray) -> dict[str, torch.Tensor]:
        """The subclass's own keys after resetting `lanes`."""
        raise NotImplementedError

    def _core_arguments(self, tensordict: TensorDictBase) -> tuple:
        """What `SharedControlCore.step` is given: the pilots' and the agent's actions (and its Q-values)."""
        raise NotImplementedError

    def _step_keys(self, out: CoreStep) -> dict[str, torch.Tensor]:
        """The subclass's own keys after the core's step `out`."""
        raise NotImplementedError
