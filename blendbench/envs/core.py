"""The shared-control core: the one place where arbitration and stepping happen.

N lanes, each a lander of one task (`tasks.py`: the lander or the reacher,
discrete or continuous actions) with its own arbitrator instance, stepped together. Each step takes the pilots' and the copilots' proposals (and
the copilots' Q-values for a rule that reads them), asks the arbitrator class
for every lane's executed action at once (`Arbitrator.decide_batch`), steps the
landers at once (`lander_step.step_landers`) and returns the new observations,
the team rewards, the terminations and the lander's infos.

The arbitrator's class must support the task's action space
(`Arbitrator.action_spaces`): the core refuses it otherwise, before any step,
then lets the class prepare for the task or refuse it (`Arbitrator.for_task`).
What an arbitrator may know, besides both proposals: the copilot's Q-values
(`needs_q_values`), each lane's state (`needs_state`, passed as `states=`), and,
after each step, the team rewards, the infos and the named live signals bound
with `bind_signal` (`observe_batch`, `signal_names`). docs/adding-an-arbitrator.md.

Everything that flies steps a core: the PettingZoo env `SharedLunarLander` is a
core with one lane; batched evaluation joins the one-lane cores of its envs
into one (`join`); copilot training wraps one in a torchrl `EnvBase`
(`copilots/ddqn/lanes.py`). A lane's episode is seeded by its own seed
(`reset`): the lander from it, the arbitrator from its child stream
(`seeding.py`), so a lane's episode is the same whatever the other lanes fly.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from blendbench.actions import COMMAND_SIZE, NO_INPUT, check_actions
from blendbench.arbitrators import Arbitrator
from blendbench.arbitrators.base import check_q_values, check_supports
from blendbench.envs.lander_step import step_landers
from blendbench.envs.landers import make_lander
from blendbench.envs.lunar_lander import BlendLunarLander
from blendbench.envs.observations import check_view, check_view_for, copilot_views
from blendbench.errors import BlendbenchError
from blendbench.seeding import ARBITRATOR_STREAM, child_seed
from blendbench.tasks import Task, get_task


@dataclass
class CoreStep:
    """What one step of the stepped lanes gave, row j for the j-th lane stepped."""

    observations: np.ndarray  # (k, obs size) float32, the pilots' (the full state); a new array every step
    rewards: list[float]  # the team reward
    terminated: list[bool]
    truncated: list[bool]
    executed: list  # the arbitrators' executed actions (ints, or [main, lateral] lists)
    sources: list[str]  # pilot, copilot or blend
    infos: list[dict]  # the lander's: `outcome` and `on_pad` when the lane's episode ended, else empty


class SharedControlCore:
    """`len(arbitrators)` lanes; lane i is arbitrated by `arbitrators[i]` (one class for all lanes)."""

    def __init__(
        self,
        arbitrators: Sequence[Arbitrator],
        copilot_obs: str = "paper",
        *,
        task: str | Task = "lunarlander",
        render_mode: str | None = None,
        **lander_settings,
    ):
        """`lander_settings`: the task's lander's (`flat`, `throttle`, `max_steps`, `scoring`; `lunar_lander.py`)."""
        task = get_task(task)
        landers = [make_lander(task, render_mode=render_mode, **lander_settings) for _ in arbitrators]
        self._setup(list(arbitrators), landers, check_view(copilot_obs), task)

    def _setup(self, arbitrators: list[Arbitrator], landers: list[BlendLunarLander], copilot_obs: str, task: Task) -> None:
        rules = {type(a) for a in arbitrators}
        if len(rules) != 1:
            raise BlendbenchError(f"a core's lanes share one arbitrator class, got {sorted(r.__name__ for r in rules)}")
        self.arbitrators, self.landers, self.copilot_obs, self.task = arbitrators, landers, copilot_obs, task
        self.rule: type[Arbitrator] = rules.pop()
        check_supports(self.rule, task)
        self.rule.for_task(arbitrators, task)
        check_view_for(copilot_obs, task)
        self.space = task.action_space
        self.lanes = len(landers)
        self.states = np.zeros((self.lanes, task.obs_size), dtype=np.float32)  # each lane's current observation (the pilot's)
        self.last_pilot_actions = np.full(self.lanes, NO_INPUT, dtype=np.int64) if not task.continuous else np.zeros((self.lanes, COMMAND_SIZE))
        self.signals: dict[str, Callable[[], float | None]] = {}  # name -> the reader of its latest value (`bind_signal`)
        self.signal_names = sorted({name for a in arbitrators for name in a.signal_names()})

    def bind_signal(self, name: str, read: Callable[[], float | None]) -> None:
        """Let arbitrators read the live signal `name`: `read()` gives its latest value (None before the first sample)."""
        self.signals[name] = read

    def _read_signals(self) -> dict[str, float | None]:
        """The latest value of every signal the lanes read, once a step; a signal nobody bound is a one-line error."""
        missing = [n for n in self.signal_names if n not in self.signals]
        if missing:
            raise BlendbenchError(
                f"arbitrator '{self.rule.name}' reads the live signal {missing[0]!r}, which nothing bound: "
                "bind it (core.bind_signal, a study's LSL stream) or pick a workload the run has (workload=input_rate)"
            )
        return {n: self.signals[n]() for n in self.signal_names}

    @classmethod
    def join(cls, cores: Sequence[SharedControlCore]) -> SharedControlCore:
        """One core whose lanes are the lanes of `cores`, in order (their landers and arbitrators, not copies)."""
        views, tasks = {c.copilot_obs for c in cores}, {c.task for c in cores}
        if len(views) != 1 or len(tasks) != 1:
            raise BlendbenchError(f"joined cores must share the task and the copilot's view, got {sorted(t.name for t in tasks)} and {sorted(views)}")
        joined = cls.__new__(cls)
        joined._setup([a for c in cores for a in c.arbitrators], [lander for c in cores for lander in c.landers], views.pop(), tasks.pop())
        for core in cores:
            joined.signals.update(core.signals)
        return joined

    def reset(self, lane: int, seed: int | None = None, options: dict | None = None) -> tuple[np.ndarray, dict]:
        """Start lane `lane`'s next episode: the lander from `seed`, the arbitrator from its child stream."""
        obs, info = self.landers[lane].reset(seed=seed, options=options)
        self.arbitrators[lane].start_episode(None if seed is None else child_seed(seed, ARBITRATOR_STREAM))
        self.states[lane] = obs
        self.last_pilot_actions[lane] = 0  # no input: action 0, or the command (0, 0)
        return obs, info

    def copilot_observations(self, pilot_actions=None, lanes: Sequence[int] | None = None) -> np.ndarray:
        """The copilots' view of the current states; Reddy's view shows `pilot_actions` (default: each lane's last one)."""
        states = self.states if lanes is None else self.states[lanes]
        if pilot_actions is None:
            pilot_actions = self.last_pilot_actions if lanes is None else self.last_pilot_actions[lanes]
        return copilot_views(self.copilot_obs, states, pilot_actions)

    def step(self, pilot_actions, copilot_actions, q_values=None, lanes: Sequence[int] | None = None) -> CoreStep:
        """Arbitrate and step the lanes `lanes` (all when None); row j of each argument is lane `lanes[j]`."""
        a_h = check_actions("pilot", pilot_actions, self.space)
        a_r = check_actions("copilot", copilot_actions, self.space)
        stepped = range(self.lanes) if lanes is None else lanes
        if len(a_h) != len(stepped) or len(a_r) != len(stepped):
            raise BlendbenchError(f"step() got {len(a_h)} pilot and {len(a_r)} copilot actions for {len(stepped)} lanes: give one a lane")
        q = check_q_values(self.rule, q_values, len(stepped))
        arbitrators = self.arbitrators if lanes is None else [self.arbitrators[i] for i in lanes]
        extra = {"states": self.states if lanes is None else self.states[lanes]} if self.rule.needs_state else {}
        executed, sources = self.rule.decide_batch(arbitrators, a_h, a_r, q, **extra)
        executed = check_actions(f"arbitrator '{self.rule.name}' executed", executed, self.space).tolist()
        landers = self.landers if lanes is None else [self.landers[i] for i in lanes]
        obs, rewards, terminated, truncated, infos = step_landers(landers, executed)
        if self.rule.observe_batch.__func__ is not Arbitrator.observe_batch.__func__:
            self.rule.observe_batch(arbitrators, a_h, rewards, infos, self._read_signals())
        if lanes is None:
            self.states[:] = obs
            self.last_pilot_actions[:] = a_h
        else:
            self.states[lanes] = obs
            self.last_pilot_actions[lanes] = a_h
        return CoreStep(obs, rewards, terminated, truncated, executed, list(sources), infos)

    def render(self, lane: int = 0):
        return self.landers[lane].render()

    def close(self) -> None:
        for lander in self.landers:
            lander.close()
