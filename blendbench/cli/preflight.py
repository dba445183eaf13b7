"""Composing every job of a command line before Hydra starts it, so a mistake is one line and nothing is made.

Hydra itself composes the config only once it runs, after making the run's
folders, and reports a bad override over several lines with exit status 1.
`preflight` composes the same config (every job of a `-m` sweep) with Hydra's
`compose` API first, turns Hydra's refusals into one line (`hydra_errors`),
and hands each composed job to the command's own checks (`run_settings`), so
every refusal comes before any folder, import of torch, or episode.

Command lines that Hydra reads in ways `compose` does not (`--config-path`,
a search path of their own together with --config-dir, a sweeper other than
the basic one) are left to Hydra and to the same checks made inside the job.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path

from omegaconf import DictConfig, OmegaConf, open_dict
from omegaconf.errors import OmegaConfBaseException

from blendbench.errors import BlendbenchError
from blendbench.cli.hydra_errors import one_line

CONFIG_MODULE = "blendbench.conf"
INFO_FLAGS = ("--help", "-h", "--hydra-help", "--info", "-i", "--cfg", "-c", "--package", "-p", "--shell-completion", "-sc",
              "--version", "--resolve", "--experimental-rerun", "--config-path", "-cp")
VALUE_FLAGS = ("--config-dir", "-cd", "--config-name", "-cn")
MULTIRUN_FLAGS = ("-m", "--multirun")

Check = Callable[[DictConfig], None]
SweepCheck = Callable[[Sequence[DictConfig], Sequence[str]], None]


def preflight(config_name: str, args: Sequence[str], check: Check, check_sweep: SweepCheck | None = None) -> list[DictConfig]:
    """Compose every job of `args` (a command line for `config_name`) and run `check` on each; [] if left to Hydra.

    `check_sweep(jobs, overrides)` then sees all jobs at once (a setting that no job uses).
    """
    from hydra.errors import HydraException

    parsed = _split_flags(args)
    if parsed is None:
        return []
    config_name, overrides, multirun = parsed[0] or config_name, parsed[1], parsed[2]
    try:
        composed = [_compose(config_name, job, multirun) for job in _jobs(overrides, multirun)]
        jobs = [cfg for cfg, _ in composed]
        for cfg in jobs:
            check(cfg)
        if check_sweep is not None:
            check_sweep(jobs, overrides)
        for _, folder in composed:  # after the settings' own checks, which name a bad setting better than its folder does
            _check_run_folder(folder, multirun)
    except (HydraException, OmegaConfBaseException) as err:
        raise one_line(err, lambda path: _keys_at(config_name, path, _group_choices(overrides))) from None
    finally:
        _clear()
    return jobs


def _split_flags(args: Sequence[str]) -> tuple[str, list[str], bool] | None:
    """(config name, overrides, multirun?) from Hydra's command line; None for what `compose` cannot follow."""
    config_name, overrides, multirun, config_dir = None, [], False, None
    items = iter(args)
    for arg in items:
        flag, _, inline = arg.partition("=") if arg.startswith("-") else (arg, "", "")
        if flag in INFO_FLAGS:
            return None
        if flag in MULTIRUN_FLAGS:
            multirun = True
        elif flag in VALUE_FLAGS:
            value = inline or next(items, "")
            if flag in ("--config-name", "-cn"):
                config_name = value
            else:
                config_dir = value
        elif arg.startswith("-"):
            return None  # a flag Hydra will explain
        else:
            overrides.append(arg)
    if config_dir is not None:
        if any(o.lstrip("+~").startswith("hydra.searchpath") for o in overrides):
            return None
        overrides.append(f"hydra.searchpath=[file://{Path(config_dir).resolve()}]")
    return config_name, overrides, multirun


def _jobs(overrides: list[str], multirun: bool) -> list[list[str]]:
    """The overrides of each job: one job, or the product of a `-m` sweep's values (Hydra's basic sweeper)."""
    from hydra._internal.core_plugins.basic_sweeper import BasicSweeper
    from hydra.core.override_parser.overrides_parser import OverridesParser
    from hydra.errors import OverrideParseException

    parser = OverridesParser.create()
    parsed = []
    for override in overrides:
        try:
            parsed.extend(parser.parse_overrides([override]))
        except OverrideParseException as err:
            raise BlendbenchError(f"{override!r} cannot be read: {one_line(err)}") from None
    if not multirun:
        return [overrides]
    [batch] = BasicSweeper.split_arguments(parsed, max_batch_size=None)
    return batch


def _compose(config_name: str, overrides: list[str], multirun: bool = False) -> tuple[DictConfig, str | None]:
    """The job's config, less Hydra's own settings, and the folder Hydra will make for it (`_run_folder`)."""
    from hydra import compose, initialize_config_module
    from hydra.core.global_hydra import GlobalHydra
    from hydra.errors import HydraException

    if not GlobalHydra.instance().is_initialized():
        initialize_config_module(CONFIG_MODULE, version_base="1.3")
    try:
        cfg = compose(config_name, overrides, return_hydra_config=True)
    except HydraException:  # a missing config is one too (an IOError): preflight words it
        raise
    except OSError as err:  # a config group's option too long to be a file name (`pilot=<5,000 characters>`)
        raise _unreadable_option(err, overrides) from None
    folder = _run_folder(cfg.hydra, multirun)
    with open_dict(cfg):
        del cfg["hydra"]
    OmegaConf.resolve(_without_hydra_resolvers(cfg))
    return cfg, folder


def _run_folder(hydra: DictConfig, multirun: bool) -> str | None:
    """`hydra.run.dir` (`hydra.sweep.dir` for `-m`) resolved; None where only the job can resolve it.

    That is one naming Hydra's run (`${hydra:job.name}`), or a setting still to be given (the study's
    `participant`, which the command's own check asks for).
    """
    from omegaconf.errors import InterpolationToMissingValueError, MissingMandatoryValue

    from blendbench.cli.run_dirs import register_resolver

    key = "sweep" if multirun else "run"
    if "${hydra:" in OmegaConf.to_container(hydra[key], resolve=False)["dir"]:
        return None
    register_resolver()
    try:
        return hydra[key].dir
    except (MissingMandatoryValue, InterpolationToMissingValueError):
        return None


def _check_run_folder(folder: str | None, multirun: bool) -> None:
    """Refuse a run folder (`_run_folder`) that cannot be made: under a file, a name too long."""
    from blendbench.files import check_name_lengths, check_writable_folder
    from blendbench.cli.run_dirs import note_existing_above

    if folder is None:
        return
    what = f"Hydra's run folder (hydra.{'sweep' if multirun else 'run'}.dir)"
    check_name_lengths(folder, what)
    check_writable_folder(folder, what)
    note_existing_above(folder)  # a refused job removes what Hydra makes below it (run_dirs.py)


def _unreadable_option(err: OSError, overrides: list[str]) -> BlendbenchError:
    """The override whose config file could not even be looked for (`err`), as one line with its group's options."""
    from hydra.core.global_hydra import GlobalHydra

    for override in overrides:
        group, _, option = override.lstrip("+~").partition("=")
        if option and option in str(err.filename):
            options = ", ".join(GlobalHydra.instance().config_loader().get_group_options(group))
            return BlendbenchError(f"{group}={option[:20]}... ({len(option)} characters) is not allowed: {err.strerror}; "
                                   f"allowed are {options or '(none)'}")
    return BlendbenchError(f"a config cannot be read: {err.strerror}: {str(err.filename)[:200]}")


def _without_hydra_resolvers(cfg: DictConfig) -> DictConfig:
    """`cfg` less the settings that name Hydra's run (`${hydra:...}`), which only a running job can resolve."""
    plain = OmegaConf.to_container(cfg, resolve=False)
    return OmegaConf.create(_drop_hydra(plain))


def _drop_hydra(node):
    if isinstance(node, dict):
        return {k: _drop_hydra(v) for k, v in node.items() if not (isinstance(v, str) and "${hydra:" in v)}
    if isinstance(node, list):
        return [_drop_hydra(v) for v in node]
    return node


def _group_choices(overrides: Sequence[str]) -> list[str]:
    """The overrides that pick one option of a config group (`agent=lander_continuous_copilot`, `+arbitrator=ida`): they
    decide which keys there are."""
    from importlib.resources import files

    conf = files(CONFIG_MODULE)
    picks = [override.partition("=") for override in overrides if "=" in override and not override.startswith(("++", "~"))]
    return [f"{key}={value}" for key, _, value in picks
            if "," not in value and "." not in key and conf.joinpath(key.lstrip("+")).is_dir()]


def _keys_at(config_name: str, path: str, choices: list[str]) -> list[str]:
    """The settings under `path` of the config composed with the command line's group `choices` alone."""
    node, _ = _compose(config_name, choices)
    for part in filter(None, path.split(".")):
        node = node.get(part) if isinstance(node, DictConfig) else None
    return list(node.keys()) if isinstance(node, DictConfig) else []


def _clear() -> None:
    from hydra.core.global_hydra import GlobalHydra

    GlobalHydra.instance().clear()
