"""The viewer layout a recording opens with, made for reading arbitration.

Left: the world (every condition's lander over the episode's terrain, each leaving its
path so far) above one lane per condition of who was in control. Right: a tab per
condition with its pilot's, copilot's and executed actions as lanes, the copilot's
Q-values for every action (in the lanes' colours), and the episode's summary beside a
table of its steps' numbers (`steps.py`); a tab with the run's config; below them β or α,
and the reward with the return so far.
On a continuous task the actions are a plot of the three [main, lateral] commands,
and there are no Q-values.
"""

from __future__ import annotations

from collections.abc import Sequence

import rerun.blueprint as rrb

from blendbench.envs.shared_control import SharedLunarLander
from blendbench.tasks import Task, get_task
from blendbench.viewer.paths import CONFIG, CONTROL, PARAMS, REWARD, ConditionPaths
from blendbench.viewer.world import METRES_PER_UNIT

FPS = SharedLunarLander.metadata["render_fps"]
# What the world view frames, in metres with y downwards (see world.TO_METRES): the screen and a little sky.
_HALF_W, _HALF_H = METRES_PER_UNIT
WORLD_BOUNDS = rrb.VisualBounds2D(x_range=[-1.05 * _HALF_W, 1.05 * _HALF_W], y_range=[-1.5 * _HALF_H, 0.4 * _HALF_H])


def default_blueprint(condition_keys: Sequence[str], timelines: Sequence[str], task: str | Task = "lunarlander") -> rrb.Blueprint:
    """The layout for a run of `task` with these conditions over these episode timelines (paths.episode_timelines)."""
    task = get_task(task)
    world = rrb.Spatial2DView(
        name="world",
        origin="/",
        contents="/world/**",
        visual_bounds=WORLD_BOUNDS,
        overrides={ConditionPaths(key).path: _so_far(timelines) for key in condition_keys},
    )
    control = rrb.StateTimelineView(name="who was in control", origin=CONTROL)
    details = rrb.Tabs(*[_condition_details(key, task) for key in condition_keys], rrb.TextDocumentView(name="config", origin=CONFIG))
    plots = rrb.Vertical(
        details,
        rrb.TimeSeriesView(name="β / α", origin=PARAMS),
        rrb.TimeSeriesView(name="reward and return", origin=REWARD),
        row_shares=[5, 1, 2],
    )
    return rrb.Blueprint(
        rrb.Horizontal(rrb.Vertical(world, control, row_shares=[3, 1]), plots, column_shares=[0.5, 0.5]),
        rrb.TimePanel(timeline=timelines[0] if timelines else None, fps=FPS, state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
    )


def _condition_details(key: str, task: Task) -> rrb.Vertical:
    paths = ConditionPaths(key)
    episode = rrb.Tabs(
        rrb.TextDocumentView(name=f"{key}: episode", origin=paths.episode),
        rrb.DataframeView(name=f"{key}: steps", origin=paths.steps),
    )
    if task.continuous:
        return rrb.Vertical(rrb.TimeSeriesView(name=f"{key}: commands [main, lateral]", origin=paths.actions), episode, name=key, row_shares=[7, 2])
    return rrb.Vertical(
        rrb.StateTimelineView(name=f"{key}: actions", origin=paths.actions),
        rrb.TimeSeriesView(name=f"{key}: copilot's Q-values", origin=paths.q_values),
        episode,
        name=key,
        row_shares=[3, 4, 2],
    )


def _so_far(timelines: Sequence[str]) -> rrb.VisibleTimeRanges:
    """Everything from an episode's start up to the time cursor, on each episode's timeline."""
    return rrb.VisibleTimeRanges(
        [rrb.VisibleTimeRange(t, start=rrb.TimeRangeBoundary.infinite(), end=rrb.TimeRangeBoundary.cursor_relative()) for t in timelines]
    )
