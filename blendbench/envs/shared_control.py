"""# Shared-control Lunar Lander (`blendbench/SharedLunarLander-v0`)

A PettingZoo `ParallelEnv` in which a pilot and a copilot fly one lander. Each
step both propose an action; the arbitrator picks the executed one; the lander
takes one step; both agents get the team reward.

| | |
|---|---|
| Creation | `pettingzoo.make("parallel", "blendbench/SharedLunarLander-v0", arbitrator="abeta", beta=0.5)` |
| Agents | `pilot`, `copilot` |
| Actions | `Discrete(6)` each (see `blendbench/LunarLander-v0`) |
| Pilot observation | `Box(9)`: the full state, pad included |
| Copilot observation | `Box(7)` (`copilot_obs="paper"`) or `Box(15)` (`copilot_obs="reddy"`) |
| Rewards | the lander's reward, to both agents |
| infos | `executed_action`, `source` (`pilot`, `copilot` or `blend`), `pilot_action`, `copilot_action`, the arbitrator's parameters (`beta`, `alpha`), `q_values` when given; at the end `outcome` and `on_pad` |

**Q-values.** An arbitrator that reads the copilot's Q-values (`qblend`) needs
them every step: `step(actions, q_values=q)`. This keyword is blendbench's one
addition to the parallel API; without it, `step(actions)` is plain PettingZoo.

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
from typing import Any

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from blendbench.arbitrators import Arbitrator, make_arbitrator
from blendbench.envs.lunar_lander import NO_INPUT, BlendLunarLander, is_action
from blendbench.envs.observations import check_view, copilot_view, copilot_view_space
from blendbench.errors import BlendbenchError
from blendbench.seeding import ARBITRATOR_STREAM, child_seed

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
        **arbitrator_params: Any,
    ):
        if isinstance(arbitrator, Arbitrator):
            if arbitrator_params:
                raise BlendbenchError("give arbitrator parameters either to the Arbitrator or to the env, not both")
            self.arbitrator = arbitrator
        else:
            config = {"name": arbitrator} if isinstance(arbitrator, str) else dict(arbitrator)
            self.arbitrator = make_arbitrator({**config, **arbitrator_params})
        self.copilot_obs = check_view(copilot_obs)
        self.lander = BlendLunarLander(render_mode=render_mode, flat=flat, throttle=throttle, max_steps=max_steps)
        self.render_mode = render_mode
        self.possible_agents = [PILOT, COPILOT]
        self.agents: list[str] = []
        self._pilot_obs = np.zeros(9, dtype=np.float32)
        self._last_pilot_action = NO_INPUT

    @functools.cache
    def observation_space(self, agent: str) -> spaces.Box:
        if agent == PILOT:
            return self.lander.observation_space
        return copilot_view_space(self.copilot_obs, self.lander.observation_space)

    @functools.cache
    def action_space(self, agent: str) -> spaces.Discrete:
        return spaces.Discrete(self.lander.action_space.n)

    def copilot_observation(self, pilot_action: int | None = None) -> np.ndarray:
        """The copilot's view of the current state; Reddy's view shows `pilot_action` (default: the last one)."""
        action = self._last_pilot_action if pilot_action is None else pilot_action
        return copilot_view(self.copilot_obs, self._pilot_obs, action)

    def _observations(self) -> dict[str, np.ndarray]:
        return {PILOT: self._pilot_obs, COPILOT: self.copilot_observation()}

    def reset(self, seed: int | None = None, options: dict | None = None):
        self._pilot_obs, info = self.lander.reset(seed=seed, options=options)
        self.arbitrator.reset(None if seed is None else child_seed(seed, ARBITRATOR_STREAM))
        self._last_pilot_action = NO_INPUT
        self.agents = self.possible_agents[:]
        return self._observations(), {agent: dict(info) for agent in self.agents}

    def step(self, actions: dict[str, int], q_values: np.ndarray | None = None):
        if not self.agents:
            raise BlendbenchError("the episode has ended: call reset() before step()")
        missing = set(self.possible_agents) - set(actions)
        if missing:
            raise BlendbenchError(f"step() needs an action for {sorted(missing)}; agents are {self.possible_agents}")
        decision, reward, terminated, truncated, lander_info = self.arbitrate_and_step(actions[PILOT], actions[COPILOT], q_values)
        info = {
            "executed_action": decision.action,
            "source": decision.source,
            "pilot_action": int(actions[PILOT]),
            "copilot_action": int(actions[COPILOT]),
            **self.arbitrator.params(),
            **lander_info,
        }
        if q_values is not None:
            info["q_values"] = np.asarray(q_values)
        agents = self.agents
        if terminated or truncated:
            self.agents = []
        return (
            self._observations(),
            {a: reward for a in agents},
            {a: terminated for a in agents},
            {a: truncated for a in agents},
            {a: info for a in agents},
        )

    def arbitrate_and_step(self, pilot_action: int, copilot_action: int, q_values: np.ndarray | None = None):
        """One step without PettingZoo's per-agent dicts: `(decision, reward, terminated, truncated, lander_info)`.

        `step` is this plus the dicts. The new state is `self.state()`.
        """
        for agent, action in ((PILOT, pilot_action), (COPILOT, copilot_action)):
            if not is_action(action):
                raise BlendbenchError(f"{agent} action {action!r} is not allowed: actions are integers 0..5")
        decision = self.arbitrator.decide(int(pilot_action), int(copilot_action), q_values)
        return (decision, *self.execute(int(pilot_action), decision.action))

    def execute(self, pilot_action: int, executed_action: int):
        """Step the lander with an action the arbitrator already chose: `(reward, terminated, truncated, lander_info)`.

        For loops that ask many envs' arbitrators at once (`Arbitrator.decide_many`).
        """
        self._pilot_obs, reward, terminated, truncated, lander_info = self.lander.step(executed_action)
        self._last_pilot_action = pilot_action
        return reward, terminated, truncated, lander_info

    def render(self):
        return self.lander.render()

    def close(self):
        self.lander.close()

    def state(self) -> np.ndarray:
        """The full 9-value state (what the pilot sees)."""
        return self._pilot_obs
