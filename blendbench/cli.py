"""The Hydra entry points: `blendbench` (evaluate) and `blendbench-train` (train a copilot).

Both print a `BlendbenchError` as one line (`blendbench: error: ...`) and exit
with status 2; nothing is written to the leaderboard unless every condition ran.
"""

from __future__ import annotations

import sys
from pathlib import Path

import hydra
import hydra.core.hydra_config
from omegaconf import DictConfig, OmegaConf

from blendbench.errors import BlendbenchError, one_line_errors

CONFIG_PATH = "pkg://blendbench.conf"
CHOICE_GROUPS = ("arbitrator", "pilot", "copilot", "env", "logger", "comparison")



def _store_entry_point_arbitrators() -> None:
    """Give every entry-point arbitrator a config `{name: <it>}`, so `+arbitrator=<it>` works without a YAML."""
    from hydra.core.config_store import ConfigStore

    from blendbench.arbitrators import arbitrator_registry

    for name in arbitrator_registry.external_names():
        ConfigStore.instance().store(group="arbitrator", name=name, node={"name": name})


@one_line_errors("blendbench")
def _check_choices(args: list[str]) -> None:
    """Name an unknown choice of a config group (`CHOICE_GROUPS`) on one line, before Hydra composes.

    Runs that add config folders of their own (--config-dir, hydra.searchpath)
    are left to Hydra's own check, which knows those folders.
    """
    if any(a.startswith(("--config-dir", "-cd", "hydra.searchpath", "--info", "--help", "-h")) for a in args):
        return
    from hydra import initialize_config_module
    from hydra.core.global_hydra import GlobalHydra
    from hydra.core.override_parser.overrides_parser import OverridesParser
    from hydra.errors import HydraException

    try:
        overrides = OverridesParser.create().parse_overrides([a for a in args if not a.startswith("-")])
    except HydraException:
        return  # a syntax error: Hydra says where
    with initialize_config_module("blendbench.conf", version_base="1.3"):
        loader = GlobalHydra.instance().config_loader()
        for override in overrides:
            group = override.key_or_group
            if group not in CHOICE_GROUPS or override.is_delete():
                continue
            values = override.sweep_string_iterator() if override.is_sweep_override() else [override.get_value_element_as_str()]
            allowed = loader.get_group_options(group)
            for value in values:
                if value not in allowed:
                    raise BlendbenchError(f"unknown {group} '{value}': allowed are {', '.join(allowed)}")
    GlobalHydra.instance().clear()


def _in_launch_dir(path: str) -> Path:
    """`path` relative to where the command was run (also inside multirun jobs)."""
    return Path(hydra.utils.get_original_cwd()) / path  # an absolute `path` stays as it is


def _recording_path(cfg: DictConfig) -> Path | None:
    """The Rerun file the run will write (None: no file)."""
    logger = cfg.logger
    return _in_launch_dir(logger.path) if logger.name != "none" and logger.get("sink") == "file" else None


@hydra.main(config_path=CONFIG_PATH, config_name="config", version_base="1.3")
@one_line_errors("blendbench")
def _evaluate(cfg: DictConfig) -> None:
    from tqdm import tqdm

    from blendbench.arbitrators import make_arbitrator
    from blendbench.copilots.copilot import Copilot
    from blendbench.evaluation.condition import check_episode_counts, evaluate_condition
    from blendbench.evaluation.episode_store import store_path, write_run
    from blendbench.evaluation.leaderboard import upsert
    from blendbench.evaluation.preflight import check_run_outputs
    from blendbench.evaluation.table import format_table
    from blendbench.viewer import recording

    conditions = [cfg.arbitrator] if "arbitrator" in cfg else cfg.comparison.conditions
    conditions = [OmegaConf.to_container(c, resolve=True) for c in conditions]
    check_episode_counts(cfg.episodes, cfg.last_n)
    for condition in conditions:
        make_arbitrator(condition)  # every condition's parameters are checked before any episode runs
    copilot = Copilot.from_config(cfg.copilot)
    pilot = OmegaConf.to_container(cfg.pilot, resolve=True)
    env = OmegaConf.to_container(cfg.env, resolve=True)
    board = _in_launch_dir(cfg.leaderboard.path) if cfg.leaderboard.write else None
    store = store_path(board) if board and cfg.leaderboard.episodes else None
    check_run_outputs(board, store, _recording_path(cfg), Path(hydra.core.hydra_config.HydraConfig.get().runtime.output_dir))
    results = []
    with (
        recording(cfg, conditions, hydra.utils.get_original_cwd()) as recorder,
        tqdm(total=len(conditions) * cfg.episodes, unit="episode", delay=2, disable=not cfg.progress) as bar,
    ):
        for condition in conditions:
            bar.set_description(condition.get("name", "arbitrator"), refresh=False)

            def on_episode(episode, condition=condition):
                bar.update()
                if recorder:
                    recorder.log_episode(episode, condition)

            results.append(
                evaluate_condition(env, pilot, copilot, condition, cfg.seed, cfg.episodes, cfg.last_n, cfg.bootstrap, on_episode, cfg.lanes)
            )
    print(format_table(results))
    if recorder:
        print(f"recording: {len(conditions) * cfg.episodes} episode(s) written to {recorder.target}")
    if store:
        print(f"episodes: {sum(len(r.episode_log) for r in results)} record(s) written to {write_run(store, results)}")
    if board:
        path = upsert(board, results)
        print(f"leaderboard: {len(results)} row(s) written to {path}")


def evaluate() -> None:
    """`blendbench`: evaluate conditions, print the table, update the leaderboard."""
    _store_entry_point_arbitrators()
    _check_choices(sys.argv[1:])
    _evaluate()


@hydra.main(config_path=CONFIG_PATH, config_name="train", version_base="1.3")
@one_line_errors("blendbench")
def _train(cfg: DictConfig) -> None:
    from blendbench.copilots.ddqn import train_from_config

    train_from_config(cfg)


def train() -> None:
    """`blendbench-train`: train a copilot and write its checkpoint and metadata."""
    _check_choices(sys.argv[1:])
    _train()
