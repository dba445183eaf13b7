"""The per-step table of a recording: every step's numbers, for analysis (docs/viewer.md reads it into pandas).

Each condition's `/steps/<condition>` entity holds one row per step, on the episode's
own timeline and on the run's `step` timeline (`STEP`), which counts the condition's
steps across its episodes in order. A row has the episode's index and seed, the three
actions as numbers (6-way: the action's index; continuous: `<whose>_main` and
`<whose>_lateral`), the executed action's `source` as the rule chose it (Aβ's coin,
IDA's intervention, HoAI's override: `pilot`, `copilot` or `blend`), whether the two
proposed the same action (`agreed`), the step's reward, and the state the actions were
chosen in (`STATE_NAMES`, the pilot's observation: the goal's values last).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import rerun as rr

from blendbench.actions import engine_pattern
from blendbench.arbitrators import SOURCES
from blendbench.evaluation.episode import Episode
from blendbench.tasks import PAD, TARGET, Task
from blendbench.viewer.style import COMMAND_NAMES

STEP = "step"  # the timeline across a condition's episodes
LANDER_STATE = ("x", "y", "vx", "vy", "angle", "angular_velocity", "left_leg", "right_leg")  # gymnasium's 8 values
GOAL_STATE = {PAD: ("pad_x",), TARGET: ("target_x", "target_y")}


def state_names(task: Task) -> tuple[str, ...]:
    """The names of the pilot's observation values on `task`, in order."""
    return LANDER_STATE + GOAL_STATE[task.goal]


def step_columns(episode: Episode, task: Task, index: int) -> list[Any]:
    """The columns of `episode`'s rows (its `index` within its condition), one value per step."""
    values: dict[str, Any] = {"episode": np.full(episode.steps, index), "seed": np.full(episode.steps, episode.seed)}
    actions = {"pilot": episode.pilot_actions, "copilot": episode.copilot_actions, "executed": episode.executed_actions}
    for whose, chosen in actions.items():
        if task.continuous:
            values.update({f"{whose}_{part}": chosen[:, i].astype(np.float64) for i, part in enumerate(COMMAND_NAMES)})
        else:
            values[f"{whose}_action"] = chosen.astype(np.int64)
    values["source"] = np.asarray(SOURCES)[episode.sources].tolist()
    values["agreed"] = engine_pattern(episode.pilot_actions) == engine_pattern(episode.copilot_actions)
    values["reward"] = episode.rewards
    values.update({name: episode.states[:-1, i].astype(np.float64) for i, name in enumerate(state_names(task))})
    return rr.AnyValues.columns(**values)
