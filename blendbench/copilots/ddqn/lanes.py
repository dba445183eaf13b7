"""What an agent trains on: a shared-control core of `num_envs` lanes as a batched torchrl env, seen through the agent's view.

| view | size | agent |
|---|---|---|
| `paper` | 7 | the paper's copilot, the reacher's copilot (fly alone) |
| `reddy` | 15 | Reddy et al.'s copilot: the pad's x masked, a one-hot of the pilot's action (a pilot in the loop; the lander only) |
| `full` | 9 (10 on the reacher) | the trained pilot: everything, the goal included |

The lanes fly one task with discrete actions (`task`, `tasks.py`): the lander
(`lunarlander`, the default) or the reacher (`lunarreacher`).

`TrainingLanes` is a torchrl `EnvBase` of batch size `num_envs` over a
`SharedControlCore`, so torchrl's `Collector` runs it (`ddqn.py`) and the
arbitration happens in the env, as in evaluation: the agent (the copilot)
proposes, the core's arbitrator decides. Alone (views `paper`, `full`) the
arbitrator is `ai`, the agent's action; with a pilot in the loop and α > 0 it
is `qblend` with that α on the agent's Q-values. Its keys:

| key | shape | what |
|---|---|---|
| `observation` | (N, size) float32 | what the agent sees |
| `pilot_action` | (N,) int64 | the pilot's action at this state (`NO_INPUT` with no pilot) |
| `episode_return` | (N, 1) float64 | the episode's return so far: at a done step, the finished episode's |
| `action` | (N,) int64 | the agent's proposal, one of the lander's 6 |
| `q_values` | (N, 6) float64 | the agent's Q-values of this state (read by `qblend`) |
| `executed_action` | (N,) int64, in `next` | the arbitrator's executed action: what replay learns from |
| `reward`, `done`, `terminated` | (N, 1) | as torchrl has them; `done` is terminated or timed out |

With a pilot in the loop every lane has its own copy, asked exactly once per
state, batched (`Pilot.act_batch`), on the full state (the pilot is never blind);
its action is the one-hot of that state's observation and the one the arbitrator
blends with. The landers are stepped together in one process rather than one
subprocess each: a Box2D step (~20 µs) is far cheaper than passing data between
processes (reference/perf-baselines.md, section 1). (With `pipeline=true` that
process is a worker beside the learner, which gets one message a batch:
`collection.py`.)
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.data import Categorical, Composite, Unbounded
from torchrl.envs import EnvBase

from blendbench.actions import N_ACTIONS, NO_INPUT
from blendbench.arbitrators import make_arbitrator
from blendbench.envs.core import SharedControlCore
from blendbench.envs.observations import VIEW_SIZES, check_view, copilot_views
from blendbench.errors import BlendbenchError
from blendbench.pilots import make_pilot
from blendbench.tasks import LANDER, Task, get_task

FULL = "full"  # the pilot's own view: all the task's values (9, or 10 on the reacher)


def observation_size(view: str, task: str | Task = LANDER) -> int:
    """How many values the agent of `view` observes on `task`."""
    return get_task(task).obs_size if view == FULL else VIEW_SIZES[check_view(view)]


def check_pilot_in_the_loop(view: str, pilot: Mapping | None, alpha: float | None) -> None:
    """A one-line error unless the view and the pilot go together: Reddy's view needs one, the others none."""
    if view == "reddy" and pilot is None:
        raise BlendbenchError("observation 'reddy' needs a pilot in the loop: train it with agent=reddy_<pilot> (or give pilot=...)")
    if view != "reddy" and pilot is not None:
        raise BlendbenchError(f"pilot={pilot.get('name')} is not allowed with observation '{view}': only Reddy's copilot trains with a pilot")
    if alpha and pilot is None:
        raise BlendbenchError(f"alpha={alpha} is not allowed without a pilot in the loop: Q-value blending needs the pilot's action")


def training_arbitrator(alpha: float | None) -> dict:
    """The arbitrator training flies under: Q-value blending with α > 0, else the agent alone (`ai`)."""
    return {"name": "qblend", "alpha": alpha} if alpha else {"name": "ai"}


class TrainingLanes(EnvBase):
    """`num_envs` lanes of `task`; the first reset seeds lander i with `seed + i`, later ones continue its own RNG."""

    def __init__(
        self, view: str, num_envs: int, seed: int, flat: bool, pilot: Mapping | None = None, alpha: float | None = None,
        task: str | Task = LANDER,
    ):
        super().__init__(batch_size=torch.Size([num_envs]))
        n, size = num_envs, observation_size(view, task)
        self.view, self.seed = view, seed
        core_view = "paper" if view == FULL else view  # the core's own copilot view is not read here
        arbitrators = [make_arbitrator(training_arbitrator(alpha)) for _ in range(n)]
        self.core = SharedControlCore(arbitrators, core_view, task=task, flat=flat)
        self.pilots = [make_pilot(pilot, self.core.task) for _ in range(n)] if pilot is not None else None
        self.rng = np.random.default_rng(seed)  # the pilots' episode seeds
        self.started = False
        self.pilot_actions = np.full(n, NO_INPUT, dtype=np.int64)
        self.returns = np.zeros(n)
        self.observation_spec = Composite(
            observation=Unbounded(shape=(n, size)),
            pilot_action=Categorical(N_ACTIONS, shape=(n,)),
            episode_return=Unbounded(shape=(n, 1), dtype=torch.float64),
            executed_action=Categorical(N_ACTIONS, shape=(n,)),
            shape=(n,),
        )
        self.action_spec = Categorical(N_ACTIONS, shape=(n,))
        self.reward_spec = Unbounded(shape=(n, 1))

    @property
    def states(self) -> np.ndarray:
        """(N, 9), or (N, 10) on the reacher: the landers' full states."""
        return self.core.states

    def _reset(self, tensordict: TensorDictBase | None, **kwargs) -> TensorDict:
        """Reset the lanes flagged by `_reset` (all without it: seeded the first time); the others report their current state."""
        everyone = np.arange(self.core.lanes)
        if not self.started:
            self.started, lanes = True, everyone
            for i in lanes:
                self.core.reset(int(i), self.seed + int(i))
        else:
            flagged = tensordict is not None and "_reset" in tensordict.keys()
            lanes = np.flatnonzero(tensordict["_reset"].reshape(-1).numpy()) if flagged else everyone
            for i in lanes.tolist():
                self.core.reset(i)
        self.returns[lanes] = 0.0
        self.pilot_actions[lanes] = self._new_pilot_episodes(lanes)
        not_done = torch.zeros(self.core.lanes, 1, dtype=torch.bool)
        return self._output(self.states, not_done, not_done, np.full(self.core.lanes, NO_INPUT))

    def _step(self, tensordict: TensorDictBase) -> TensorDict:
        """The core arbitrates and steps every lane; the next state's pilot action is asked here, once."""
        q = tensordict.get("q_values", None) if self.core.rule.needs_q_values else None
        out = self.core.step(self.pilot_actions, tensordict["action"].numpy(), None if q is None else q.numpy())
        rewards, terminated = np.array(out.rewards), np.array(out.terminated)
        done = terminated | np.array(out.truncated)
        executed = np.array(out.executed, dtype=np.int64)
        # in place: EnvBase is a torch Module, whose attribute assignment is slow
        self.pilot_actions[:] = self._ask_pilots(np.arange(self.core.lanes), out.observations)
        self.returns += rewards
        result = self._output(out.observations, torch.from_numpy(done).unsqueeze(-1), torch.from_numpy(terminated).unsqueeze(-1), executed)
        result["reward"] = torch.from_numpy(rewards).float().unsqueeze(-1)
        return result

    def _set_seed(self, seed: int | None) -> None:
        """The lanes are seeded at construction (`seed`); torchrl's seed is not used."""

    def _output(self, states: np.ndarray, done: torch.Tensor, terminated: torch.Tensor, executed: np.ndarray) -> TensorDict:
        return TensorDict(
            {
                "observation": torch.from_numpy(self._view(states, self.pilot_actions)),
                "pilot_action": torch.from_numpy(self.pilot_actions.copy()),
                "episode_return": torch.from_numpy(self.returns.copy()).unsqueeze(-1),
                "executed_action": torch.from_numpy(np.array(executed, dtype=np.int64)),
                "done": done,
                "terminated": terminated,
            },
            batch_size=self.batch_size,
        )

    def _new_pilot_episodes(self, lanes: np.ndarray) -> np.ndarray:
        """Start the pilots' episodes of `lanes` and ask them about its first state."""
        if self.pilots is not None:
            for i in lanes:
                self.pilots[i].start_episode(int(self.rng.integers(2**63)))
        return self._ask_pilots(lanes, self.states[lanes])

    def _ask_pilots(self, lanes: np.ndarray, states: np.ndarray) -> np.ndarray:
        if self.pilots is None or len(lanes) == 0:
            return np.full(len(lanes), NO_INPUT, dtype=np.int64)
        pilots = [self.pilots[i] for i in lanes]
        return np.asarray(type(pilots[0]).act_batch(pilots, states), dtype=np.int64)

    def _view(self, states: np.ndarray, pilot_actions: np.ndarray) -> np.ndarray:
        """What the agent sees of `states`: a new array, never a view of them (the states change in place)."""
        view = states if self.view == FULL else copilot_views(self.view, states, pilot_actions)
        return np.array(view, dtype=np.float32)
