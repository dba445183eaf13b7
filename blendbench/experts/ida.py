"""IDA, interventional assistance (McMahan et al., NeurIPS 2024) on the lander, discrete or continuous.

The copilot (goal-blind) intervenes only when its action is better than the
pilot's for most candidate goals: with a goal-conditioned expert Q(s, a, g),

    T(s, a_r, a_h) = mean over g of sign(Q(s, a_r, g) - Q(s, a_h, g)),

the copilot's action a_r is executed when T > margin, else the pilot's a_h.
The candidate goals are the task's (`Task.candidate_goals`): on the landers the
9 pad positions, x in {-0.8, -0.6, ..., 0.8}. The true goal in the state is never
read: it is overwritten by each candidate.

The expert is picked by the task (`for_task`, which the core calls before any step):

| task | expert | Q(s, a, g) |
|---|---|---|
| `lunarlander` | the trained pilot (`agent=trained_pilot`, `pilots/trained.py`): a DDQN over the 9 values | its 6 Q-values with obs[8] set to g |
| `lunarlander_continuous` | the continuous expert (`agent=lander_continuous_expert`, `copilots/sac/actor.py`'s `ContinuousExpert`): SAC over the 9 values | its critic min(Q0, Q1) of (s with obs[8] = g, a) |

Both were trained on the real terrain with random pads, seeing the pad. `expert=`
names another checkpoint of the task's kind. A task without a finite set of
goals (the reachers': targets anywhere in the sky) is refused.

Default margin 0.99, the default of IDA's `InterventionFunction`
(bmcmahan2016/IDA, intervention/functions.py): with 9 goals, T takes values in
steps of 1/9, so the copilot acts only when all 9 pads prefer its action.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from pathlib import Path

import numpy as np

from blendbench.actions import CONTINUOUS, DISCRETE
from blendbench.arbitrators.base import COPILOT, PILOT, Arbitrator, select
from blendbench.arbitrators.registry import register_arbitrator
from blendbench.errors import BlendbenchError
from blendbench.settings import PATH, number_in
from blendbench.tasks import GOAL_START, LANDER, TASKS, Task

CONTINUOUS_LANDER = TASKS["lunarlander_continuous"]


def goal_advantage(q: np.ndarray, pilot_actions: np.ndarray, copilot_actions: np.ndarray) -> np.ndarray:
    """T for each row of `q` (N, goals, 6): the mean over goals of sign(Q(a_r) - Q(a_h))."""
    rows = np.arange(len(q))
    diff = q[rows, :, copilot_actions] - q[rows, :, pilot_actions]
    return np.sign(diff).mean(axis=1)


def candidate_states(states: np.ndarray, goals: np.ndarray) -> np.ndarray:
    """(N * k, obs size): each state once per candidate goal of `goals` (k, goal size), the goal's values replaced."""
    repeated = np.repeat(np.asarray(states, dtype=np.float64), len(goals), axis=0)
    repeated[:, GOAL_START:] = np.tile(goals, (len(states), 1))
    return repeated


def command_advantage(critic: Callable, states: np.ndarray, pilot_commands: np.ndarray, copilot_commands: np.ndarray,
                      candidates: np.ndarray) -> np.ndarray:
    """T (N,) for continuous commands (N, 2): `critic(obs, actions)` -> Q (rows,) is asked once, for all
    N x k (state, goal) rows of the `candidates` (k, goal size) with the copilot's command and then with the pilot's."""
    rows = candidate_states(states, candidates)
    goals = len(candidates)
    a_r = np.repeat(np.asarray(copilot_commands, dtype=np.float64), goals, axis=0)
    a_h = np.repeat(np.asarray(pilot_commands, dtype=np.float64), goals, axis=0)
    q = np.asarray(critic(np.concatenate([rows, rows]), np.concatenate([a_r, a_h])))
    diff = (q[: len(rows)] - q[len(rows) :]).reshape(len(states), goals)
    return np.sign(diff).mean(axis=1)


@functools.cache
def load_continuous_expert(path: Path):
    """The `ContinuousExpert` at `path`, read once per process: a condition's lanes share it (one critic call a step)."""
    from blendbench.copilots.sac.actor import ContinuousExpert

    return ContinuousExpert.load(path)


def _is_continuous(checkpoint: Path) -> bool:
    from blendbench.copilots.common.loading import is_continuous_checkpoint

    return is_continuous_checkpoint(checkpoint)


@register_arbitrator("ida")
class InterventionalAssistance(Arbitrator):
    """The copilot's action when it beats the pilot's for the task's candidate goals (T > margin), else the pilot's."""

    action_spaces = (DISCRETE, CONTINUOUS)
    needs_state = True
    settings = {"margin": number_in(-1.0, 1.0, why="(T lies in [-1, 1])"), "expert": PATH}

    def __init__(self, margin: float = 0.99, expert: str | None = None):
        super().__init__()
        self.margin = self.setting("margin", margin)
        self.expert_override = Path(expert).resolve() if expert else None
        self.task: Task | None = None
        # until a core names the task: the lander whose kind of expert `expert` is (none: the discrete lander's)
        self._bind(CONTINUOUS_LANDER if expert and _is_continuous(self.expert_override) else LANDER)

    def _bind(self, task: Task) -> None:
        """Load the expert of `task` (the override, else the task's shipped one); a task without candidate goals is one line."""
        if task.candidate_goals is None:
            raise BlendbenchError(
                f"arbitrator 'ida' needs a finite set of candidate goals (the lander's 9 pads), and env {task.name}'s goal is "
                f"{task.goal_description}, which can lie anywhere: pick lunarlander or lunarlander_continuous, or another arbitrator"
            )
        if task == self.task:
            return
        self._check_expert_kind(task)
        if task.continuous:
            from blendbench.copilots.sac.actor import shipped_continuous_expert

            self.expert = self.expert_override or shipped_continuous_expert()
            self._critic = load_continuous_expert(self.expert)
            self._layers, self.expert_metadata = None, self._critic.metadata
        else:
            from blendbench.pilots.trained import SHIPPED, load_trained

            self.expert = self.expert_override or SHIPPED
            self._layers, self.expert_metadata = load_trained(self.expert)
            self._critic = None
        self.task, self.candidates = task, task.candidate_goals

    def _check_expert_kind(self, task: Task) -> None:
        """One line when `expert=` names a checkpoint of the other action space's kind."""
        if self.expert_override is None or _is_continuous(self.expert_override) == task.continuous:
            return
        if task.continuous:
            kind, wanted = "a discrete (DDQN)", "agent=lander_continuous_expert"
        else:
            kind, wanted = "a continuous (SAC)", "agent=trained_pilot"
        raise BlendbenchError(
            f"arbitrator 'ida' got expert={self.expert_override}, {kind} expert, and env {task.name} has {task.action_space} actions: "
            f"name a checkpoint written by blendbench-train {wanted}, or leave expert out (the task's shipped one)"
        )

    @classmethod
    def for_task(cls, arbitrators, task: Task) -> None:
        """Each lane's expert is the task's (the discrete lander's trained pilot, the continuous lander's SAC expert)."""
        for arbitrator in arbitrators:
            arbitrator._bind(task)

    @classmethod
    def expert_q_values(cls, arbitrator: InterventionalAssistance, states: np.ndarray) -> np.ndarray:
        """Q(s, a, g) for every row and candidate goal: (N, k goals, 6) (the discrete expert's)."""
        from blendbench.networks.network import forward

        q = forward(arbitrator._layers, candidate_states(states, arbitrator.candidates))
        return q.reshape(len(states), len(arbitrator.candidates), -1)

    @classmethod
    def expert_critic(cls, arbitrator: InterventionalAssistance) -> Callable:
        """The continuous expert's critic, (obs (rows, obs size), actions (rows, 2)) -> min(Q0, Q1) (rows,)."""
        return arbitrator._critic.critic_batch

    @classmethod
    def decide_batch(cls, arbitrators, pilot_actions, copilot_actions, q_values=None, states=None):
        """One expert pass for all lanes (they share the expert in a condition)."""
        pilot_actions, copilot_actions = np.asarray(pilot_actions), np.asarray(copilot_actions)
        if pilot_actions.ndim == 2:
            return cls._decide_commands(arbitrators, pilot_actions, copilot_actions, states)
        q = cls.expert_q_values(arbitrators[0], states)
        if any(a._layers is not arbitrators[0]._layers for a in arbitrators):
            q = np.concatenate([cls.expert_q_values(a, s[None]) for a, s in zip(arbitrators, states)])
        margins = np.array([a.margin for a in arbitrators])
        intervene = goal_advantage(q, pilot_actions, copilot_actions) > margins
        return np.where(intervene, copilot_actions, pilot_actions), [COPILOT if i else PILOT for i in intervene.tolist()]

    @classmethod
    def _decide_commands(cls, arbitrators, pilot_commands, copilot_commands, states):
        """The continuous rule: T from the expert's critic, N x k rows in one call when the lanes share the expert."""
        if any(a._critic is None for a in arbitrators):
            raise BlendbenchError("arbitrator 'ida' got continuous commands with a discrete expert: let the core bind the task (for_task) first")
        if any(a._critic is not arbitrators[0]._critic for a in arbitrators):
            t = np.concatenate([command_advantage(cls.expert_critic(a), s[None], h[None], r[None], a.candidates)
                                for a, s, h, r in zip(arbitrators, states, pilot_commands, copilot_commands)])
        else:
            t = command_advantage(cls.expert_critic(arbitrators[0]), states, pilot_commands, copilot_commands, arbitrators[0].candidates)
        intervene = t > np.array([a.margin for a in arbitrators])
        return select(intervene, copilot_commands, pilot_commands), [COPILOT if i else PILOT for i in intervene.tolist()]

    def params(self):
        return {"margin": self.margin}
