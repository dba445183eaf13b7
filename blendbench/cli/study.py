"""`blendbench-study`: run the human study, analyse it, clone a pilot, list LSL streams.

usage: blendbench-study COMMAND [ARGS ...]

The paper's human study (Singh & Heard 2023): a person flies the lander with the keyboard under each
arbitrator, NASA-TLX after each trial, physiological streams (LSL) recorded beside the episodes.

commands:
  run participant=P01 [Hydra overrides]   fly (or resume) a participant's session (conf/study.yaml)
  analyze STUDY_DIR [--last-n 30]         Tables I-III, statistics, figures
  clone TRIAL_DIR... --out FILE.pt        train the `cloned` pilot on recorded trials
  streams                                 the LSL streams in reach (to set up a sensor)

common command lines:
  blendbench-study run participant=P01                                              a person at the keyboard
  blendbench-study run participant=S01 pilot=laggy break_s=0 confirm_start=false   a dry run, no one at the keyboard
  blendbench-study analyze study
  blendbench-study COMMAND --help                                                   each command's own help

A `BlendbenchError` is printed as one line (`blendbench-study: error: ...`), exit status 2.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import hydra
from omegaconf import DictConfig

from blendbench.errors import BlendbenchError, one_line_errors

PROG = "blendbench-study"


@hydra.main(config_path="pkg://blendbench.conf", config_name="study", version_base="1.3")
@one_line_errors(PROG, "every trial flown is saved; the same command resumes where this one stopped")
def _run(cfg: DictConfig) -> None:
    from blendbench.study.session import run_session

    check_study(cfg)  # again: a command line that preflight leaves to Hydra (--config-dir, ...) was not checked
    run_session(cfg, Path(cfg.dir))


@one_line_errors(PROG)
def _before_hydra(args: list[str]) -> None:
    """`run --help`, or the composed config checked (the participant id first) before Hydra makes any folder for it.

    Then each participant's session lock is taken, and held until the process ends: a second session is refused here.
    """
    from blendbench.cli.help import print_help_if_asked
    from blendbench.cli.preflight import preflight
    from blendbench.study.session_lock import hold

    print_help_if_asked("blendbench-study run", args)
    for cfg in preflight("study", args, check_study):
        hold(Path(cfg.dir, cfg.participant), cfg.participant)


def check_study(cfg: DictConfig) -> None:
    """The settings a session needs right, checked on the composed config (so `++participant=` is seen too)."""
    from omegaconf import OmegaConf

    from blendbench.settings import flag, whole_number
    from blendbench.study.protocol import participant_index, plan_trials
    from blendbench.study.session import recording_source
    from blendbench.study.state import STATE_FILE, read_planned_state

    if OmegaConf.is_missing(cfg, "participant"):
        raise BlendbenchError("which participant? blendbench-study run participant=P01")
    participant_index(cfg.participant)
    whole_number("seed", cfg.seed, 0)
    whole_number("episodes", cfg.episodes, 1)
    whole_number("training_episodes", cfg.training_episodes, 1)
    _seconds("break_s", cfg.break_s, "a finite number of seconds >= 0", lambda s: s >= 0)
    _seconds("physio.resolve_timeout_s", cfg.physio.resolve_timeout_s, "a finite number of seconds > 0", lambda s: s > 0)
    for key in ("confirm_start", "progress"):
        flag(key, cfg[key])
    flag("tlx.pairwise", cfg.tlx.pairwise)
    recording_source(cfg.pilot.name, cfg.source)
    state = Path(cfg.dir, cfg.participant, STATE_FILE)
    if state.exists():  # a broken state file, or another plan, refused before Hydra adds a session folder beside it
        trials = plan_trials(OmegaConf.to_container(cfg.trials, resolve=True), cfg.participant, cfg.seed, cfg.episodes)
        read_planned_state(state, cfg.participant, [t.to_dict() for t in trials])


def _seconds(key: str, value, allowed: str, within) -> float:
    """`value` if it is a finite number that `within` accepts (inf would wait forever), else a one-line error."""
    import math

    from blendbench.settings import number

    seconds = number(key, value)
    if not (math.isfinite(seconds) and within(seconds)):
        raise BlendbenchError(f"{key}={value} is not allowed: {key} must be {allowed}")
    return seconds


def _parser(command: str, description: str, examples: str) -> argparse.ArgumentParser:
    """The argument parser of `blendbench-study COMMAND`, its help ending with its common command lines."""
    return argparse.ArgumentParser(
        prog=f"{PROG} {command}", description=description, epilog=f"common command lines:\n{examples}",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )


@one_line_errors(PROG)
def _analyze(argv: list[str]) -> None:
    parser = _parser(
        "analyze",
        "The paper's Tables I-III, the statistical tests and the figures of a study folder, written to --out and printed as markdown.",
        "  blendbench-study analyze study                           every participant of study/, into study/analysis/\n"
        "  blendbench-study analyze study --last-n 10 --out t10     Table I over the last 10 episodes of each trial, into t10/\n"
        "  blendbench-study analyze study --physio-channels HR=HeartRate,RR=BreathingRate   the streams' own channel labels",
    )
    parser.add_argument("study_dir", type=Path, help="the study folder: one subfolder per participant (blendbench-study run's dir)")
    parser.add_argument("--out", type=Path, default=None, help="where to write (default: STUDY_DIR/analysis)")
    parser.add_argument("--last-n", type=int, default=30, help="episodes per trial averaged for Table I (default: %(default)s)")
    parser.add_argument("--workload", choices=("raw", "weighted"), default="raw", help="Table I's workload: raw or weighted TLX (default: %(default)s)")
    parser.add_argument("--physio-channels", default="HR=HR,HRV=HRV,RR=RR",
                        help="Table III's columns as COLUMN=channel label (default: %(default)s)")
    args = parser.parse_args(argv)
    from blendbench.study.analysis import analyze_study, parse_channels  # scipy and pandas: after --help

    report = analyze_study(args.study_dir, args.out, args.last_n, args.workload, parse_channels(args.physio_channels),
                           say=lambda line: print(line, file=sys.stderr, flush=True))  # progress apart from the report
    print(report)


@one_line_errors(PROG)
def _clone(argv: list[str]) -> None:
    parser = _parser(
        "clone",
        "Train the `cloned` pilot (pilot=cloned) on recorded trials: every step's pilot observation and previous action in, the pilot's action out; a seeded 10% of the episodes held out.",
        "  blendbench-study clone study/P01/BL1-v0 --out p01.pt                 one trial of participant P01\n"
        "  blendbench-study clone study/P01/BL1-v0 study/P01/BL2-v0 --out p01.pt --epochs 50   two trials, longer",
    )
    parser.add_argument("trials", type=Path, nargs="+", help="trial folders (e.g. study/P01/BL1-v0)")
    parser.add_argument("--out", type=Path, required=True, help="the model file (.pt; its .json goes beside it)")
    parser.add_argument("--epochs", type=int, default=30, help="passes over the recorded steps (default: %(default)s)")
    parser.add_argument("--seed", type=int, default=0, help="fixes the held-out episodes and the initial weights (default: %(default)s)")
    args = parser.parse_args(argv)
    from blendbench.study.cloning import train_clone  # torch: after --help

    metadata = train_clone(args.trials, args.out, args.epochs, args.seed)
    print(f"{args.out}: {metadata['examples']} examples, held-out accuracy {metadata['held_out_accuracy']}")


@one_line_errors(PROG)
def _streams(argv: list[str]) -> None:
    parser = _parser(
        "streams",
        "List the LSL streams in reach (name, type, source id, rate, channel labels, host), to set up a sensor.",
        "  blendbench-study streams               listen 2 s\n"
        "  blendbench-physio-sim & blendbench-study streams --wait 5   a simulated sensor, then the list",
    )
    parser.add_argument("--wait", type=float, default=2.0, help="seconds to listen (default: %(default)s)")
    args = parser.parse_args(argv)
    import pylsl

    from blendbench.study.physio import channel_labels

    found = pylsl.resolve_streams(args.wait)
    for info in found:
        labels = channel_labels(pylsl.StreamInlet(info).info(timeout=args.wait))
        print(f"name={info.name()!r} type={info.type()!r} source_id={info.source_id()!r} "
              f"{info.nominal_srate():g} Hz channels={labels} host={info.hostname()}")
    if not found:
        print(f"no LSL stream in reach after {args.wait:g} s")


COMMANDS = {"analyze": _analyze, "clone": _clone, "streams": _streams}


def main() -> None:
    command, rest = (sys.argv[1], sys.argv[2:]) if len(sys.argv) > 1 else ("", [])
    if command == "run":
        _before_hydra(rest)
        sys.argv = [f"{sys.argv[0]} run", *rest]
        _run()
    elif command in COMMANDS:
        COMMANDS[command](rest)
    elif command in ("-h", "--help"):
        print(USAGE)
    else:
        print(USAGE if not command else f"{USAGE}\n{PROG}: error: unknown command {command!r}: choose run, {', '.join(COMMANDS)}",
              file=sys.stderr)
        sys.exit(2)


USAGE = __doc__.split("\n\n", 1)[1].rsplit("\n\n", 1)[0]
