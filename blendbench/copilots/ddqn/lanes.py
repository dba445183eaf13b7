"""What an agent trains on: a shared-control core of `num_envs` lanes as a batched torchrl env, seen through the agent's view.

The views are `envs/observations.py`'s: `paper` (the paper's and the reacher's
copilots, flying alone), `reddy` (Reddy et al.'s copilot, a pilot in the loop;
the discrete lander's alone) and `full` (the trained pilot: the goal included).

The lanes fly one task with discrete actions (`task`, `tasks.py`): the lander
(`lunarlander`, the default) or the reacher (`lunarreacher`).

`TrainingLanes` is `common/lanes.py`'s `Lanes` (a torchrl `EnvBase` over a
`SharedControlCore`, run by torchrl's `Collector`, `ddqn/train.py`) with discrete
actions and a pilot in the loop: the agent (the copilot)
proposes, the core's arbitrator decides. Alone (views `paper`, `full`) the
arbitrator is `ai`, the agent's action; with a pilot in the loop and α > 0 it
is `qblend` with that α on the agent's Q-values. Its keys, beside the common ones:

| key | shape | what |
|---|---|---|
| `pilot_action` | (N,) int64 | the pilot's action at this state (`NO_INPUT` with no pilot) |
| `action` | (N,) int64 | the agent's proposal, one of the lander's 6 |
| `q_values` | (N, 6) float64 | the agent's Q-values of this state (read by `qblend`) |
| `executed_action` | (N,) int64, in `next` | the arbitrator's executed action: what replay learns from |

With a pilot in the loop every lane has its own copy, asked exactly once per
state, batched (`Pilot.act_batch`), on the full state (the pilot is never blind);
its action is the one-hot of that state's observation and the one the arbitrator
blends with. (With `pipeline=true` the lanes' process is a worker beside the
learner, which gets one message a batch: `collection.py`.)
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import torch
from tensordict import TensorDictBase
from torchrl.data import Categorical

from blendbench.actions import N_ACTIONS, NO_INPUT
from blendbench.arbitrators import make_arbitrator
from blendbench.copilots.common.lanes import Lanes
from blendbench.envs.core import CoreStep, SharedControlCore
from blendbench.envs.observations import FULL
from blendbench.errors import BlendbenchError
from blendbench.pilots import make_pilot
from blendbench.tasks import LANDER, Task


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


class TrainingLanes(Lanes):
    """`num_envs` lanes of discrete `task`, a pilot in each (Reddy's view) or none."""

    def __init__(
        self, view: str, num_envs: int, seed: int, flat: bool, pilot: Mapping | None = None, alpha: float | None = None,
        task: str | Task = LANDER,
    ):
        n = num_envs
        core_view = "paper" if view == FULL else view  # the core's own copilot view is not read here
        core = SharedControlCore([make_arbitrator(training_arbitrator(alpha)) for _ in range(n)], core_view, task=task, flat=flat)
        specs = {"pilot_action": Categorical(N_ACTIONS, shape=(n,)), "executed_action": Categorical(N_ACTIONS, shape=(n,))}
        super().__init__(core, view, seed, specs, Categorical(N_ACTIONS, shape=(n,)))
        self.pilot_actions = np.full(n, NO_INPUT, dtype=np.int64)
        self.pilots = [make_pilot(pilot, core.task) for _ in range(n)] if pilot is not None else None
        self.rng = np.random.default_rng(seed)  # the pilots' episode seeds

    def _reset_keys(self, lanes: np.ndarray) -> dict[str, torch.Tensor]:
        """Start the pilots' episodes of `lanes` and ask them about its first state."""
        if self.pilots is not None:
            for i in lanes:
                self.pilots[i].start_episode(int(self.rng.integers(2**63)))
        self.pilot_actions[lanes] = self._ask_pilots(lanes, self.states[lanes])
        return self._keys(np.full(self.core.lanes, NO_INPUT))

    def _core_arguments(self, tensordict: TensorDictBase) -> tuple:
        q = tensordict.get("q_values", None) if self.core.rule.needs_q_values else None
        return self.pilot_actions, tensordict["action"].numpy(), None if q is None else q.numpy()

    def _step_keys(self, out: CoreStep) -> dict[str, torch.Tensor]:
        """The executed actions; the next state's pilot actions are asked here, once."""
        # in place: EnvBase is a torch Module, whose attribute assignment is slow
        self.pilot_actions[:] = self._ask_pilots(np.arange(self.core.lanes), out.observations)
        return self._keys(out.executed)

    def _pilot_actions(self) -> np.ndarray:
        return self.pilot_actions

    def _keys(self, executed) -> dict[str, torch.Tensor]:
        return {
            "pilot_action": torch.from_numpy(self.pilot_actions.copy()),
            "executed_action": torch.from_numpy(np.array(executed, dtype=np.int64)),
        }

    def _ask_pilots(self, lanes: np.ndarray, states: np.ndarray) -> np.ndarray:
        if self.pilots is None or len(lanes) == 0:
            return np.full(len(lanes), NO_INPUT, dtype=np.int64)
        pilots = [self.pilots[i] for i in lanes]
        return np.asarray(type(pilots[0]).act_batch(pilots, states), dtype=np.int64)
