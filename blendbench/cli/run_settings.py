"""Checks of a run's top-level settings (seed, bootstrap, lanes, β, α, ...), made on the composed config.

They run before Hydra starts the run (`cli_preflight`) and again at the top of
each job, so a bad value stops the run before the first episode, on one line
that names the value and what is allowed. They import nothing heavy (no torch),
so a refusal costs little more than the config's composition.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from blendbench.errors import BlendbenchError
from blendbench.settings import flag, number, seed_number, shown, whole_number

ALGORITHMS = ("ddqn", "sac")  # blendbench-train's: DDQN (copilots/ddqn/), SAC for the continuous copilots (copilots/sac/)


def check_evaluate(cfg: Mapping[str, Any]) -> None:
    """The settings of `blendbench` (conf/config.yaml) that no later check looks at before the first episode."""
    seed_number("seed", cfg["seed"])
    whole_number("episodes", cfg["episodes"], 1)
    if cfg["last_n"] is not None and not 1 <= whole_number("last_n", cfg["last_n"], 1) <= cfg["episodes"]:
        raise BlendbenchError(f"last_n={cfg['last_n']} is not allowed: it must be null or a whole number in 1..episodes ({cfg['episodes']})")
    whole_number("bootstrap", cfg["bootstrap"], 1)
    whole_number("lanes", cfg["lanes"], 1)
    flag("progress", cfg["progress"])
    flag("leaderboard.write", cfg["leaderboard"]["write"])
    flag("leaderboard.episodes", cfg["leaderboard"].get("episodes", True))
    from blendbench.results.leaderboard import check_path

    check_path(cfg["leaderboard"]["path"])
    for key in ("beta", "alpha"):
        number(key, cfg[key])
    from omegaconf import OmegaConf

    from blendbench.arbitrators import make_arbitrator  # numpy and the env's constants: no torch
    from blendbench.arbitrators.base import check_supports
    from blendbench.envs.landers import checked_env
    from blendbench.pilots.factory import checked_pilot
    from blendbench.tasks import get_task

    env = checked_env(OmegaConf.to_container(cfg["env"], resolve=True))  # the settings' types and ranges (settings.py)
    checked_pilot(OmegaConf.to_container(cfg["pilot"], resolve=True), env["name"])
    task = get_task(env["name"])
    for condition in conditions_of(cfg):
        _check_condition_numbers(condition)
        arbitrator = make_arbitrator(OmegaConf.to_container(condition, resolve=True))  # its parameters, before any episode
        check_supports(type(arbitrator), task)


def check_train(cfg: Mapping[str, Any]) -> None:
    """The settings of `blendbench-train` (conf/train.yaml) checked before anything is built."""
    seed_number("seed", cfg["seed"])
    algorithm = cfg.get("algorithm", "ddqn")
    if algorithm not in ALGORITHMS:
        raise BlendbenchError(f"algorithm={shown(algorithm)} is not allowed: algorithm must be one of {', '.join(ALGORITHMS)}")
    for name in ("progress", "compile", "flat"):
        if name in cfg:  # compile: DDQN's alone (conf/trainer/ddqn.yaml)
            flag(name, cfg[name])


def conditions_of(cfg: Mapping[str, Any]) -> Sequence[Mapping[str, Any]]:
    """The run's arbitrator configs: the `+arbitrator=` one, else the comparison's."""
    if "arbitrator" in cfg:
        return [cfg["arbitrator"]]
    if "comparison" not in cfg:
        raise BlendbenchError(f"env={cfg['env']['name']} has no default comparison (conf/comparison/{cfg['env']['name']}.yaml): name one with +arbitrator=...")
    return list(cfg["comparison"]["conditions"])


def _check_condition_numbers(condition: Mapping[str, Any]) -> None:
    """β and α given to an arbitrator are numbers: `true` is not taken for 1."""
    for key in ("beta", "alpha"):
        if key in condition and isinstance(condition[key], (bool, str)):
            raise BlendbenchError(f"arbitrator.{key}={shown(condition[key])} is not allowed: {key} must be a number in [0, 1]")
