"""# Shared-control Lunar Lander (`blendbench/SharedLunarLander-v0` and the other tasks')

A PettingZoo `ParallelEnv` in which a pilot and a copilot fly one lander. Each
step both propose an action; the arbitrator picks the executed one; the lander
takes one step; both agents get the team reward. One class for every task
(`task=`, `tasks.py`), registered under each task's id:
`blendbench/SharedLunarLanderContinuous-v0`, `blendbench/SharedLunarReacher-v0`,
`blendbench/SharedLunarReacherContinuous-v0`.

| | |
|---|---|
| Creation | `pettingzoo.make("parallel", "blendbench/SharedLunarLander-v0", arbitrator="abeta", beta=0.5)` |
| Agents | `pilot`, `copilot` |
| Actions | the task's, the same for both: `Discrete(6)` (see `blendbench/LunarLander-v0`) or `Box(2)` |
| Pilot observation | the full state, goal included: `Box(9)` (lander) or `Box(10)` (reacher) |
| Copilot observation | `Box(7)` (`copilot_obs="paper"`, every task) or `Box(15)` (`copilot_obs="reddy"`, the discrete lander) |
| Rewards | the lander's reward, to both agents |
| infos | `executed_action`, `source` (`pilot`, `copilot` or `blend`), `pilot_action`, `copilot_action`, the arbitrator's parameters (`beta`, `alpha`), `q_values` when given; at the end `outcome` and `on_pad` |

**One lane of the core.** The env is a `SharedControlCore` (`core.py`) with
one lane: `step` is the core's step plus PettingZoo's per-agent dicts, and the
batched evaluation joins the cores of many such envs into one.

**Q-values.** An arbitrator that reads the copilot's Q-values (`qblend`,
`needs_q_values`) needs them every step: `step(actions, q_values=q)`; the core
refuses to step without them. This keyword is blendbench's one addition to the
parallel API; without it, `step(actions)` is plain PettingZoo.

**Reddy's view and the pilot's action.** Reddy's copilot sees a one-hot of the
pilot's action of the *same* step. In a parallel env every observation is made
before either agent acts, so the copilot observation this env returns carries
the pilot's action of the previous step (0, no input, after reset). A loop that
asks the pilot first can give the copilot the current one with
`copilot_observation(pilot_action)`; blendbench's evaluation does, and queries
the pilot exactly once per step (Reddy's code queried it twice).
"""

from __future__ import annotations

import functools
from collections.abc import Mapping
from typing import Any

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from blendbench.arbitrators import Arbitrator, make_arbitrator
from blendbench.envs.core import SharedControlCore
from blendbench.envs.landers import lander_settings
from blendbench.envs.lunar_lander import BlendLunarLander
from blendbench.envs.observations import copilot_view_space
from blendbench.errors import BlendbenchError
from blendbench.tasks import Task

PILOT, COPILOT = "pilot", "copilot"


class SharedLunarLander(ParallelEnv):
    metadata = {"render_modes": ["human", "rgb_array"], "name": "shared_lunar_lander_v0", "is_parallelizable": True, "render_fps": 50}

    def __init__(
        self,
        arbitrator: Arbitrator | str | dict = "abeta",
        copilot_obs: str = "paper",
        render_mode: str | None = None,
        flat: bool = False,
        throttle: float = 0.75,
        max_steps: int = 1000,
        task: str | Task = "lunarlander",
        scoring: str = "blendbench",
        **arbitrator_params: Any,
    ):
        if isinstance(arbitrator, Arbitrator):
            if arbitrator_params:
                raise BlendbenchError("give arbitrator parameters either to the Arbitrator or to the env, not both")
        else:
            config = {"name": arbitrator} if isinstance(arbitrator, str) else dict(arbitrator)
            arbitrator = make_arbitrator({**config, **arbitrator_params})
        self.core = SharedControlCore(
            [arbitrator], copilot_obs, task=task, render_mode=render_mode, flat=flat, throttle=throttle, max_steps=max_steps, scoring=scoring
        )
        self.render_mode = render_mode
        self.possible_agents = [PILOT, COPILOT]
        self.agents: list[str] = []

    @classmethod
    def from_config(cls, env_config: Mapping[str, Any], arbitrator, copilot_obs: str = "paper", render_mode: str | None = None):
        """The env an env config (`conf/env/*.yaml`: the task's name, flat, throttle, max_steps, scoring) describes, with `arbitrator`.

        `arbitrator` is an Arbitrator or its config (a name, or `{name | _target_, **params}`).
        """
        if not isinstance(arbitrator, Arbitrator):
            arbitrator = make_arbitrator(arbitrator)
        settings = lander_settings(env_config)  # checked: a bad value or a key the task does not take is one line
        task = env_config.get("name", "lunarlander")
        return cls(arbitrator, copilot_obs=copilot_obs, render_mode=render_mode, task=task, **settings)

    @property
    def arbitrator(self) -> Arbitrator:
        return self.core.arbitrators[0]

    @property
    def lander(self) -> BlendLunarLander:
        return self.core.landers[0]

    @property
    def copilot_obs(self) -> str:
        return self.core.copilot_obs

    @functools.cache
    def observation_space(self, agent: str) -> spaces.Box:
        if agent == PILOT:
            return self.lander.observation_space
        return copilot_view_space(self.copilot_obs, self.lander.observation_space)

    @functools.cache
    def action_space(self, agent: str) -> spaces.Space:
        space = self.lander.action_space
        return spaces.Box(space.low, space.high, dtype=np.float32) if self.task.continuous else spaces.Discrete(space.n)

    @property
    def task(self) -> Task:
        return self.core.task

    def copilot_observation(self, pilot_action: int | None = None) -> np.ndarray:
        """The copilot's view of the current state; Reddy's view shows `pilot_action` (default: the last one)."""
        return self.core.copilot_observations(None if pilot_action is None else [pilot_action])[0].copy()

    def _observations(self) -> dict[str, np.ndarray]:
        return {PILOT: self.state(), COPILOT: self.copilot_observation()}

    def reset(self, seed: int | None = None, options: dict | None = None):
        _, info = self.core.reset(0, seed, options)
        self.agents = self.possible_agents[:]
        return self._observations(), {agent: dict(info) for agent in self.agents}

    def step(self, actions: dict[str, int], q_values: np.ndarray | None = None):
        if not self.agents:
            raise BlendbenchError("the episode has ended: call reset() before step()")
        missing = set(self.possible_agents) - set(actions)
        if missing:
            raise BlendbenchError(f"step() needs an action for {sorted(missing)}; agents are {self.possible_agents}")
        q = None if q_values is None else np.asarray(q_values)[None]
        out = self.core.step([actions[PILOT]], [actions[COPILOT]], q)
        info = {
            "executed_action": out.executed[0],
            "source": out.sources[0],
            "pilot_action": _plain(actions[PILOT]),
            "copilot_action": _plain(actions[COPILOT]),
            **self.arbitrator.params(),
            **out.infos[0],
        }
        if q_values is not None:
            info["q_values"] = np.asarray(q_values)
        agents, reward, terminated, truncated = self.agents, out.rewards[0], out.terminated[0], out.truncated[0]
        if terminated or truncated:
            self.agents = []
        return (
            self._observations(),
            {a: reward for a in agents},
            {a: terminated for a in agents},
            {a: truncated for a in agents},
            {a: info for a in agents},
        )

    def render(self):
        return self.core.render()

    def close(self):
        self.core.close()

    def state(self) -> np.ndarray:
        """The full state (what the pilot sees: the goal included); a copy."""
        return self.core.states[0].copy()


def _plain(action):
    """A 6-way action as an int, a continuous command as a list of two floats (as `executed_action` is)."""
    return int(action) if np.ndim(action) == 0 else np.asarray(action, dtype=np.float64).tolist()
