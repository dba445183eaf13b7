"""Logging a run's Episodes into one Rerun recording, a whole episode at a time.

An Episode already holds every step as arrays, so each entity gets one `send_columns`
call per episode, after the episode ends: no per-step logging calls. Where each thing
goes is in `paths.py`; how it looks, in `style.py`.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import rerun as rr

from blendbench.arbitrators import SOURCES
from blendbench.evaluation.episode import Episode
from blendbench.evaluation.metrics import episode_metrics
from blendbench.viewer import style
from blendbench.viewer.paths import ACTION_LANES, CONFIG, PAD, TERRAIN, WORLD, ConditionPaths, condition_key, episode_timeline
from blendbench.viewer.world import TO_METRES, lander_outlines, pad_flags, path_segments


class RerunRecorder:
    """Writes the Episodes of a run's conditions to one recording stream.

    `conditions` are the arbitrator configs of the run, in order (their order picks
    their colours); `log_episode` takes each Episode with the config it was flown under.
    `target` says where the stream goes, for messages.
    """

    def __init__(self, stream: rr.RecordingStream, conditions: Sequence[Mapping[str, Any]], target: str = "the stream"):
        self.stream = stream
        self.target = target
        self._episodes_logged: Counter[str] = Counter()
        self._worlds_logged: set[str] = set()  # timelines whose terrain and flags are in
        stream.log(WORLD, TO_METRES, static=True)
        for i, condition in enumerate(conditions):
            self._log_styles(ConditionPaths(condition_key(condition)), style.condition_color(i))

    def log_config(self, markdown: str) -> None:
        """The run's resolved config, once, as a static document."""
        self.stream.log(CONFIG, rr.TextDocument(markdown, media_type=rr.MediaType.MARKDOWN), static=True)

    def log_episode(self, episode: Episode, condition: Mapping[str, Any]) -> None:
        """Every step of `episode` on its own timeline, under `condition`'s entities."""
        key = condition_key(condition)
        index = self._episodes_logged[key]
        self._episodes_logged[key] += 1
        timeline = episode_timeline(index, episode.seed)
        if timeline not in self._worlds_logged:
            self._log_world(episode, timeline)
            self._worlds_logged.add(timeline)
        paths = ConditionPaths(key)
        self._log_flight(paths, episode, timeline)
        self._log_lanes(paths, episode, timeline)
        self._log_series(paths, episode, timeline)
        self._log_summary(paths, episode, timeline, index)

    def close(self) -> None:
        """Send everything logged and let go of the sink (a file gets its footer)."""
        self.stream.flush()
        self.stream.disconnect()

    def _log_styles(self, paths: ConditionPaths, color: int) -> None:
        log = self.stream.log
        log(paths.lander, rr.LineStrips2D.from_fields(colors=color, radii=rr.Radius.ui_points(1.5)), static=True)
        log(paths.path, rr.LineStrips2D.from_fields(colors=color & 0xFFFFFF99, radii=rr.Radius.ui_points(1.0)), static=True)
        log(paths.control, rr.StateConfiguration(values=list(style.CONTROL_STATES), colors=style.CONTROL_COLORS), static=True)
        actions = rr.StateConfiguration(
            values=[str(a) for a in range(len(style.ACTION_NAMES))], labels=list(style.ACTION_NAMES), colors=style.ACTION_COLORS
        )
        for whose in ACTION_LANES:
            log(paths.action(whose), actions, static=True)
        log(paths.q_values, rr.SeriesLines(names=list(style.ACTION_NAMES), colors=style.ACTION_COLORS), static=True)
        log(paths.reward, rr.SeriesLines(names=f"{paths.key} reward", colors=color, widths=1.0), static=True)
        log(paths.episode_return, rr.SeriesLines(names=f"{paths.key} return", colors=color, widths=2.5), static=True)

    def _log_world(self, episode: Episode, timeline: str) -> None:
        """The terrain and the flags, which every condition's flight of this episode shares."""
        start = [rr.TimeColumn(timeline, sequence=[0])]
        ground = rr.LineStrips2D.columns(strips=[episode.terrain], colors=[style.TERRAIN_COLOR], radii=[rr.Radius.ui_points(2.0)])
        self.stream.send_columns(TERRAIN, indexes=start, columns=ground)
        flags = rr.LineStrips2D.columns(strips=pad_flags(episode.terrain, episode.pad_bounds), colors=[style.PAD_COLOR] * 2)
        self.stream.send_columns(PAD, indexes=start, columns=flags.partition([2]))

    def _log_flight(self, paths: ConditionPaths, episode: Episode, timeline: str) -> None:
        """The lander at every state (steps 0..T) and the path, one segment per step."""
        states = rr.TimeColumn(timeline, sequence=np.arange(episode.steps + 1))
        self.stream.send_columns(paths.lander, indexes=[states], columns=rr.LineStrips2D.columns(strips=lander_outlines(episode.states)))
        moves = rr.TimeColumn(timeline, sequence=np.arange(1, episode.steps + 1))
        self.stream.send_columns(paths.path, indexes=[moves], columns=rr.LineStrips2D.columns(strips=path_segments(episode.states)))

    def _log_lanes(self, paths: ConditionPaths, episode: Episode, timeline: str) -> None:
        """Who was in control, and each action, as state lanes that change only where the value does."""
        agreed = episode.pilot_actions == episode.copilot_actions
        lanes = {
            paths.control: np.where(agreed, style.AGREED, np.asarray(SOURCES)[episode.sources]),
            paths.action("pilot"): episode.pilot_actions.astype(str),
            paths.action("copilot"): episode.copilot_actions.astype(str),
            paths.action("executed"): episode.executed_actions.astype(str),
        }
        for entity, values in lanes.items():
            steps, states = _state_changes(values)
            changes = [rr.TimeColumn(timeline, sequence=steps)]
            self.stream.send_columns(entity, indexes=changes, columns=rr.StateChange.columns(state=states))

    def _log_series(self, paths: ConditionPaths, episode: Episode, timeline: str) -> None:
        """Per step: the copilot's Q-value of every action, β or α, the reward and the return so far."""
        steps = [rr.TimeColumn(timeline, sequence=np.arange(episode.steps))]
        send = self.stream.send_columns
        send(paths.q_values, indexes=steps, columns=rr.Scalars.columns(scalars=episode.q_values))
        for name, value in episode.params.items():
            send(paths.param(name), indexes=steps, columns=rr.Scalars.columns(scalars=np.full(episode.steps, value)))
        send(paths.reward, indexes=steps, columns=rr.Scalars.columns(scalars=episode.rewards))
        send(paths.episode_return, indexes=steps, columns=rr.Scalars.columns(scalars=np.cumsum(episode.rewards)))

    def _log_summary(self, paths: ConditionPaths, episode: Episode, timeline: str, index: int) -> None:
        """The episode's seed, outcome and metrics: a document to read and values to query."""
        facts = {"episode": index, "seed": episode.seed, "outcome": episode.outcome, "on_pad": episode.on_pad, "steps": episode.steps}
        metrics = episode_metrics(episode)
        columns = [
            *rr.TextDocument.columns(text=[_summary_markdown(facts, metrics)], media_type=[rr.MediaType.MARKDOWN]),
            *rr.AnyValues.columns(**{name: [value] for name, value in {**facts, **metrics}.items()}),
        ]
        self.stream.send_columns(paths.episode, indexes=[rr.TimeColumn(timeline, sequence=[0])], columns=columns)


def _state_changes(values: np.ndarray) -> tuple[np.ndarray, list[str]]:
    """The steps where `values` changes (step 0 included) and the new values, then a reset after the last step."""
    starts = np.flatnonzero(np.r_[True, values[1:] != values[:-1]])
    return np.r_[starts, len(values)], [*values[starts].tolist(), ""]


def _summary_markdown(facts: Mapping[str, Any], metrics: Mapping[str, float]) -> str:
    """One line of facts, then the metrics as a one-row table."""
    head = " · ".join(f"{name} **{value}**" for name, value in facts.items())
    names = " | ".join(metrics)
    values = " | ".join(f"{value:.4g}" for value in metrics.values())
    return f"{head}\n\n| {names} |\n|{'---|' * len(metrics)}\n| {values} |\n"
