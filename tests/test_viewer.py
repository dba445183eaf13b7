"""Rerun recordings: written for real, read back with Rerun's own reader (rerun.chunk.RrdReader)."""

import functools
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from omegaconf import OmegaConf
from rerun.chunk import RrdReader

from blendbench.arbitrators import SOURCES
from blendbench.envs.lunar_reacher import TARGET_RADIUS, BlendLunarReacher
from blendbench.errors import BlendbenchError
from blendbench.evaluation.condition import Condition, evaluate
from blendbench.evaluation.metrics import episode_metrics
from blendbench.pilots import Pilot
from blendbench.pilots.base import register_pilot
from blendbench.pilots.optimal import heuristic_command
from blendbench.viewer import recording
from blendbench.viewer.paths import CONFIG, PAD, TARGET, TERRAIN, WORLD, ConditionPaths, condition_key, episode_timeline
from blendbench.viewer.files import viewer_executable
from blendbench.viewer.world import METRES_PER_UNIT
from cli_helpers import run_cli

ENV = {"name": "lunarlander", "max_steps": 120}
PILOT = {"name": "laggy", "lag_prob": 0.8, "base": "optimal"}
CONDITIONS = [{"name": "hoai"}, {"name": "abeta", "beta": 0.5}]
EPISODES = 3
BIN = Path(sys.executable).parent


class LinearCopilot:
    """A stand-in copilot: Q-values from a fixed random linear map of its 7-value view (one or a batch)."""

    view = "paper"
    name = "linear"

    def __init__(self, seed=0):
        rng = np.random.default_rng(seed)
        self.weights, self.bias = rng.normal(size=(6, 7)), rng.normal(size=6)

    def q_values(self, observation):
        return self.weights @ observation + self.bias

    def q_values_batch(self, observations):
        return observations @ self.weights.T + self.bias


def run_config(path, **logger):
    logger = {"name": "rerun", "sink": "file", "path": str(path), **logger}
    return OmegaConf.create({"seed": 0, "episodes": EPISODES, "pilot": PILOT, "env": ENV, "logger": logger})


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    """Two conditions, three episodes each, recorded to a file: (path, {condition key: episodes})."""
    path = tmp_path_factory.mktemp("recording") / "run.rrd"
    episodes = {}
    with recording(run_config(path), CONDITIONS) as recorder:
        for condition in CONDITIONS:
            log = functools.partial(recorder.log_episode, condition=condition)
            result = evaluate(Condition(ENV, PILOT, condition, episodes=EPISODES, bootstrap=10), LinearCopilot(), on_episode=log)
            episodes[condition_key(condition)] = result.episode_log
    return path, episodes


def read(path, entity, timeline=None):
    """The rows `entity` has on `timeline` (None: its static rows), as {column: values}, in time order."""
    columns = {}
    for chunk in RrdReader(path).store().stream():
        wanted = chunk.is_static if timeline is None else timeline in chunk.timeline_names
        if chunk.entity_path == entity and wanted:
            batch = chunk.to_record_batch()
            for name in batch.schema.names:
                columns.setdefault(name, []).extend(batch.column(name).to_pylist())
    if timeline is not None and columns:
        order = np.argsort(columns[timeline], kind="stable")
        columns = {name: [values[i] for i in order] for name, values in columns.items()}
    return columns


def per_step(path, entity, timeline, steps):
    """A state lane's value at each of `steps` steps, from its changes."""
    rows = read(path, entity, timeline)
    changes, states = np.array(rows[timeline]), [s[0] for s in rows["StateChange:state"]]
    return [states[np.searchsorted(changes, t, side="right") - 1] for t in range(steps)]


def test_a_condition_key_is_one_entity_path_part():
    assert condition_key({"name": "abeta", "beta": 0.5}) == "abeta_beta0.5"
    assert condition_key({"name": "qblend", "alpha": 0.25}) == "qblend_alpha0.25"
    assert condition_key({"_target_": "my_package.rules.Cautious", "gain": 2}) == "Cautious_gain2"
    assert condition_key({"name": "my rule/v2"}) == "my_rule_v2"


def test_every_condition_logs_every_entity(recorded):
    path, episodes = recorded
    entities = set(RrdReader(path).store().schema().entity_paths())
    assert {CONFIG, WORLD, TERRAIN, PAD} <= entities
    for key in episodes:
        paths = ConditionPaths(key)
        lanes = [paths.control, paths.action("pilot"), paths.action("copilot"), paths.action("executed")]
        assert {paths.lander, paths.path, *lanes, paths.q_values, paths.reward, paths.episode_return, paths.episode} <= entities
    assert ConditionPaths("abeta_beta0.5").param("beta") in entities
    assert RrdReader(path).blueprints(), "the default blueprint travels with the file"


def test_each_episode_has_its_own_timeline_with_a_row_per_step(recorded):
    path, episodes = recorded
    for key, flown in episodes.items():
        paths = ConditionPaths(key)
        for index, episode in enumerate(flown):
            timeline = episode_timeline(index, episode.seed)
            assert len(read(path, paths.lander, timeline)[timeline]) == episode.steps + 1  # from reset to the end
            for entity in (paths.path, paths.q_values, paths.reward, paths.episode_return):
                assert len(read(path, entity, timeline)[timeline]) == episode.steps, entity
        total = sum(e.steps for e in flown)
        for entity in (paths.q_values, paths.reward, paths.episode_return, paths.steps):  # and on `step`, end to end
            steps = [t for chunk in RrdReader(path).store().stream() if chunk.entity_path == entity and not chunk.is_static
                     for t in chunk.to_record_batch().column("step").to_pylist()]
            assert sorted(steps) == list(range(total)), entity


def test_actions_and_the_control_lane_match_the_episode(recorded):
    path, episodes = recorded
    for key, flown in episodes.items():
        paths = ConditionPaths(key)
        for index, episode in enumerate(flown):
            timeline = episode_timeline(index, episode.seed)
            lane = {whose: per_step(path, paths.action(whose), timeline, episode.steps) for whose in ("pilot", "copilot", "executed")}
            assert lane["executed"] == [str(a) for a in episode.executed_actions]
            assert lane["pilot"] == [str(a) for a in episode.pilot_actions]
            assert lane["copilot"] == [str(a) for a in episode.copilot_actions]
            control = per_step(path, paths.control, timeline, episode.steps)
            assert control == [SOURCES[s] for s in episode.sources]  # the rule's choice, also where the two agreed
            for t, who in enumerate(control):  # the lane is what the env executed
                if who in ("pilot", "copilot"):
                    assert lane["executed"][t] == lane[who][t]


def test_q_values_rewards_and_beta_are_the_episodes(recorded):
    path, episodes = recorded
    paths = ConditionPaths("abeta_beta0.5")
    episode = episodes[paths.key][0]
    timeline = episode_timeline(0, episode.seed)
    np.testing.assert_allclose(read(path, paths.q_values, timeline)["Scalars:scalars"], episode.q_values, rtol=1e-6)
    np.testing.assert_allclose(np.ravel(read(path, paths.reward, timeline)["Scalars:scalars"]), episode.rewards)
    np.testing.assert_allclose(np.ravel(read(path, paths.episode_return, timeline)["Scalars:scalars"]), np.cumsum(episode.rewards))
    assert set(np.ravel(read(path, paths.param("beta"), timeline)["Scalars:scalars"])) == {0.5}


def doc_block(heading):
    """The first python block under `heading` in docs/viewer.md."""
    text = (Path(__file__).resolve().parents[1] / "docs" / "viewer.md").read_text()
    return text.split(heading, 1)[1].split("```python\n", 1)[1].split("```", 1)[0]


def test_the_step_table_reads_into_pandas_as_the_doc_shows(recorded, capsys):
    """The doc's block, run as it stands: every step of every episode, in order on `step`, with the episode's numbers."""
    path, episodes = recorded
    namespace = {}
    exec(doc_block("### The step table, into pandas").replace("runs/abeta.rrd", str(path)), namespace)
    steps = namespace["steps"]
    assert "pilot" in capsys.readouterr().out
    for key, flown in episodes.items():
        rows = steps[steps["condition"] == key]
        assert rows["step"].tolist() == list(range(sum(e.steps for e in flown)))  # one timeline across the episodes
        assert rows["episode"].tolist() == [i for i, e in enumerate(flown) for _ in range(e.steps)]
        joined = {name: np.concatenate([getattr(e, name) for e in flown]) for name in ("executed_actions", "pilot_actions", "sources", "rewards")}
        assert rows["executed_action"].tolist() == joined["executed_actions"].tolist()
        assert rows["pilot_action"].tolist() == joined["pilot_actions"].tolist()
        assert rows["source"].tolist() == [SOURCES[s] for s in joined["sources"]]
        np.testing.assert_allclose(rows["reward"], joined["rewards"])
        states = np.concatenate([e.states[:-1] for e in flown])
        np.testing.assert_allclose(rows[["x", "y", "vx", "vy", "angle", "angular_velocity", "left_leg", "right_leg", "pad_x"]], states, rtol=1e-6)
        agreed = np.concatenate([e.pilot_actions == e.copilot_actions for e in flown])
        assert rows["agreed"].tolist() == agreed.tolist()
    abeta = steps[steps["condition"] == "abeta_beta0.5"]
    assert set(abeta[abeta["agreed"]]["source"]) == {"pilot", "copilot"}  # the coin's choice, also where the two agreed


def test_each_episode_carries_its_seed_outcome_and_metrics(recorded):
    path, episodes = recorded
    for key, flown in episodes.items():
        for index, episode in enumerate(flown):
            timeline = episode_timeline(index, episode.seed)
            summary = read(path, ConditionPaths(key).episode, timeline)
            assert summary["seed"] == [[episode.seed]] and summary["outcome"] == [[episode.outcome]]
            for metric, value in episode_metrics(episode).items():
                assert summary[metric][0][0] == pytest.approx(value), metric
            assert episode.outcome in summary["TextDocument:text"][0][0]


def test_the_resolved_config_is_static_markdown(recorded):
    path, _ = recorded
    config = read(path, CONFIG)
    assert config["TextDocument:media_type"] == [["text/markdown"]]
    assert "episodes: 3" in config["TextDocument:text"][0][0] and "name: laggy" in config["TextDocument:text"][0][0]


def test_rerun_itself_can_load_the_file(recorded):
    path, _ = recorded
    verify = subprocess.run([viewer_executable(), "rrd", "verify", str(path)], capture_output=True, text=True, timeout=60)
    assert verify.returncode == 0, verify.stderr


def test_a_failed_run_leaves_no_file(tmp_path):
    path = tmp_path / "failed.rrd"
    with pytest.raises(KeyboardInterrupt), recording(run_config(path), CONDITIONS):
        raise KeyboardInterrupt
    assert list(tmp_path.iterdir()) == []


def test_logger_none_records_nothing_and_bad_logger_settings_are_named(tmp_path):
    with recording(OmegaConf.create({"logger": {"name": "none"}}), CONDITIONS) as recorder:
        assert recorder is None
    with pytest.raises(BlendbenchError, match="logger.sink='disk' is not allowed: choose file, spawn, connect"):
        with recording(run_config(tmp_path / "x.rrd", sink="disk"), CONDITIONS):
            pass
    with pytest.raises(BlendbenchError, match="is a folder"):
        with recording(run_config(tmp_path), CONDITIONS):
            pass


@pytest.mark.parametrize("content", [None, b"not a recording", "truncated"])
def test_the_viewer_command_refuses_a_missing_or_broken_file_in_one_line(tmp_path, recorded, content):
    path = tmp_path / "x.rrd"
    if content == "truncated":
        path.write_bytes(recorded[0].read_bytes()[:300])
    elif content is not None:
        path.write_bytes(content)
    out = subprocess.run([str(BIN / "blendbench-view"), str(path)], capture_output=True, text=True, timeout=60)
    assert out.returncode == 2
    assert out.stderr.count("\n") == 1 and out.stderr.startswith("blendbench-view: error:") and str(path) in out.stderr


def test_the_command_line_records_every_episode(tmp_path):
    path = tmp_path / "x.rrd"
    out = run_cli("+arbitrator=abeta", "beta=0.5", "episodes=2", "logger=rerun", f"logger.path={path}", "leaderboard.write=false", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    assert f"recording: 2 episode(s) written to {path}" in out.stdout
    lander = ConditionPaths("abeta_beta0.5").lander
    timelines = {t for chunk in RrdReader(path).store().stream() if chunk.entity_path == lander for t in chunk.timeline_names}
    assert sorted(t[:5] for t in timelines) == ["ep000", "ep001", "step"]  # each episode's, and the one across them
    config = read(path, CONFIG)["TextDocument:text"][0][0]
    assert "beta: 0.5" in config and "name: rerun" in config


# -- the other tasks: the reacher's target, continuous commands ----------------------

@register_pilot("test_aiming")
class AimingPilot(Pilot):
    """gymnasium's heuristic aimed at the goal (the pad, or the target): commands, or the optimal pilot's 6-way split."""

    tasks = ("lunarreacher", "lunarlander_continuous")

    def __init__(self, continuous: bool = False):
        super().__init__()
        self.continuous = continuous

    @classmethod
    def act_batch(cls, pilots, observations):
        commands = np.array([_aim(row) for row in np.asarray(observations).tolist()])
        if pilots[0].continuous:
            return commands
        return 3 * (commands[:, 0] > -0.5) + np.where(commands[:, 1] < -0.5, 1, np.where(commands[:, 1] > 0.5, 2, 0))


def _aim(row):
    x, y, vx, vy, angle, spin, leg_l, leg_r, *goal = row
    goal_y = goal[1] if len(goal) == 2 else 0.0
    return heuristic_command(x - goal[0], y - goal_y, vx, vy, angle, spin, leg_l, leg_r)


class CommandCopilot:
    """A stand-in continuous copilot: commands from a fixed random linear map of its 7-value view, squashed into [-1, 1]."""

    view = "paper"
    name = "linear_commands"
    continuous = True

    def __init__(self, seed=0):
        self.weights = np.random.default_rng(seed).normal(size=(2, 7))

    def propose_batch(self, observations):
        return np.tanh(observations @ self.weights.T), None


TASK_RUNS = {  # task: (the pilot, the copilot, the conditions)
    "lunarreacher": ({"name": "test_aiming"}, LinearCopilot, [{"name": "hoai"}, {"name": "abeta", "beta": 0.5}]),
    "lunarlander_continuous": ({"name": "test_aiming", "continuous": True}, CommandCopilot, [{"name": "blend", "beta": 0.5}, {"name": "abeta", "beta": 0.5}]),
}


@pytest.fixture(scope="module", params=list(TASK_RUNS))
def task_recorded(request, tmp_path_factory):
    """A run of another task, recorded: (path, task, {condition key: episodes})."""
    task = request.param
    pilot, copilot, conditions = TASK_RUNS[task]
    env = {"name": task, "max_steps": 300}
    path = tmp_path_factory.mktemp(task) / "run.rrd"
    cfg = OmegaConf.create({"seed": 0, "episodes": 2, "pilot": pilot, "env": env, "logger": {"name": "rerun", "sink": "file", "path": str(path)}})
    episodes = {}
    with recording(cfg, conditions) as recorder:
        for condition in conditions:
            log = functools.partial(recorder.log_episode, condition=condition)
            result = evaluate(Condition(env, pilot, condition, episodes=2, bootstrap=10), copilot(), on_episode=log)
            episodes[condition_key(condition)] = result.episode_log
    return path, task, episodes


def test_the_reacher_shows_its_target_and_no_flags(task_recorded):
    path, task, episodes = task_recorded
    entities = set(RrdReader(path).store().schema().entity_paths())
    if task != "lunarreacher":
        assert PAD in entities and TARGET not in entities
        return
    assert TARGET in entities and PAD not in entities
    rx, ry = BlendLunarReacher.radius_in_obs()
    for index, episode in enumerate(next(iter(episodes.values()))):
        timeline = episode_timeline(index, episode.seed)
        [circle] = read(path, TARGET, timeline)["LineStrips2D:strips"]
        circle = np.array(circle)
        centre = episode.states[0, 8:10]
        assert np.allclose(((circle - centre) / [rx, ry]) ** 2 @ [1, 1], 1.0, atol=1e-5)  # on the circle of the target's radius
        metres = (circle - centre) * METRES_PER_UNIT
        assert np.allclose(np.hypot(*metres.T), TARGET_RADIUS, rtol=1e-5)  # a circle in metres
        table = read(path, ConditionPaths(next(iter(episodes))).steps, timeline)
        np.testing.assert_allclose(np.ravel(table["target_x"]), episode.states[:-1, 8], rtol=1e-6)  # the goal, named
        np.testing.assert_allclose(np.ravel(table["target_y"]), episode.states[:-1, 9], rtol=1e-6)


def test_continuous_commands_are_two_scalars_and_discrete_actions_a_lane(task_recorded):
    path, task, episodes = task_recorded
    for key, flown in episodes.items():
        paths = ConditionPaths(key)
        for index, episode in enumerate(flown):
            timeline = episode_timeline(index, episode.seed)
            for whose, actions in (("pilot", episode.pilot_actions), ("copilot", episode.copilot_actions), ("executed", episode.executed_actions)):
                if task == "lunarlander_continuous":
                    table = read(path, paths.steps, timeline)
                    np.testing.assert_allclose(np.ravel(table[f"{whose}_main"]), actions[:, 0], rtol=1e-6)
                    np.testing.assert_allclose(np.ravel(table[f"{whose}_lateral"]), actions[:, 1], rtol=1e-6)
                    rows = read(path, paths.action(whose), timeline)
                    assert rows[timeline] == list(range(episode.steps))
                    np.testing.assert_allclose(rows["Scalars:scalars"], actions, rtol=1e-6)
                else:
                    assert per_step(path, paths.action(whose), timeline, episode.steps) == [str(a) for a in actions]
            control = per_step(path, paths.control, timeline, episode.steps)
            assert control == [SOURCES[s] for s in episode.sources]
            has_q = read(path, paths.q_values, timeline)
            assert (len(has_q.get(timeline, [])) == episode.steps) == (task == "lunarreacher")


def test_a_continuous_commands_lanes_are_named_main_and_lateral(task_recorded):
    path, task, episodes = task_recorded
    paths = ConditionPaths(next(iter(episodes)))
    style_rows = read(path, paths.action("executed"))
    if task == "lunarlander_continuous":
        assert style_rows["SeriesLines:names"] == [["executed main", "executed lateral"]]
        assert not read(path, paths.q_values)  # no Q-values to name
    else:
        assert "StateConfiguration:values" in style_rows


def test_rerun_itself_can_load_another_tasks_file(task_recorded):
    verify = subprocess.run([viewer_executable(), "rrd", "verify", str(task_recorded[0])], capture_output=True, text=True, timeout=60)
    assert verify.returncode == 0, verify.stderr
