"""Running a participant's session: the trials of their plan, in order, resuming where the last session stopped.

For each trial that is not done yet:

1. a timed break (before every trial with a person but the session's first),
2. the experimenter starts it (Enter in the terminal),
3. the episodes are flown and every step recorded (with the physiology streams, if any),
4. the recording is written atomically: staged in `<participant>/.partial`, then
   moved into place with one `os.replace`,
5. NASA-TLX is asked (if the trial asks for it) and written to `tlx.json`.

A session stopped in step 3 (Ctrl-C, the window closed) loses that trial's
episodes and starts it again next time; nothing written before is touched. A
session stopped in step 5 asks only the TLX next time.

Recordings say where the pilot's actions came from: `source: human` for the
keyboard pilot, `simulated` for every other pilot (and for a keyboard driven by
a script, with `source=simulated`). A simulated participant also answers the
NASA-TLX by itself, from a seeded model (`answers.py`), which its `tlx.json`
names; a person answers in the terminal.
"""

from __future__ import annotations

import shutil
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from blendbench import __version__
from blendbench.envs.shared_control import SharedLunarLander
from blendbench.errors import BlendbenchError
from blendbench.evaluation.episode import QCopilot, run_episode
from blendbench.pilots import Pilot, make_pilot
from blendbench.pilots.keyboard import WindowClosed
from blendbench.seeding import episode_seeds
from blendbench.study.answers import SimulatedAnswers, terminal
from blendbench.study.files import write_json_atomic
from blendbench.study.live_signal import LiveSignal, bind_live_signals
from blendbench.study.physio import PhysioRecorder, StreamRecording
from blendbench.study.protocol import Trial, participant_index, plan_trials
from blendbench.study.recording import RecordedEpisode, StampedPilot, stamp, write_dataset
from blendbench.study.session_lock import held
from blendbench.study.state import ParticipantState
from blendbench.study.tlx import ask_tlx

Ask = Callable[[str], str]
HUMAN_PILOT = "keyboard"  # the one pilot whose recordings are a person's


class Session:
    """One sitting of one participant: the config, the shared copilot, pilot and physiology recorder."""

    def __init__(self, cfg: DictConfig, study_dir: Path, copilot: QCopilot, ask: Ask | None):
        self.cfg = cfg
        self.ask = ask
        self.copilot = copilot
        trials = plan_trials(OmegaConf.to_container(cfg.trials, resolve=True), cfg.participant, cfg.seed, cfg.episodes)
        self.state = ParticipantState.open(study_dir / cfg.participant, cfg.participant, trials)
        self.pilot_config = OmegaConf.to_container(cfg.pilot, resolve=True)
        self.env_config = OmegaConf.to_container(cfg.env, resolve=True)
        self.source = recording_source(self.pilot_config["name"], cfg.source)
        self.flown_this_session = False
        self.real_time = None  # the last flown trial's keyboard-window timing (pilots/real_time.py), for its record

    def run(self) -> None:
        """Fly (and ask about) every trial not done yet."""
        shutil.rmtree(self.state.folder / ".partial", ignore_errors=True)  # a write cut short last time
        todo = [t for t in self.state.trials if not self.state.done(t)]
        if not todo:
            print(f"{self.cfg.participant} has done every trial: nothing to do")
            return
        pilot = make_pilot(self.pilot_config, self.env_config.get("name", "lunarlander"))
        physio = self._physio(todo)
        try:
            for trial in todo:
                try:
                    self._run_trial(trial, pilot, physio)
                except (KeyboardInterrupt, WindowClosed) as err:
                    raise BlendbenchError(
                        f"session stopped during trial {trial.name} ({err or 'Ctrl-C'}): every trial done before is saved; "
                        f"`blendbench-study run participant={self.cfg.participant}` resumes at {trial.name}"
                    ) from None
        finally:
            if physio is not None:
                physio.close()
        print(f"{self.cfg.participant}: every trial done; results in {self.state.folder}")

    def _physio(self, todo: list[Trial]) -> PhysioRecorder | None:
        streams = OmegaConf.to_container(self.cfg.physio.streams, resolve=True)
        if not streams or not any(t.human for t in todo):
            return None
        return PhysioRecorder(streams, self.cfg.physio.resolve_timeout_s)

    def _run_trial(self, trial: Trial, pilot: Pilot, physio: PhysioRecorder | None) -> None:
        label = f"{trial.name} (trial {self.state.position(trial) + 1} of {len(self.state.trials)})"
        if not self.state.flown(trial):
            if trial.human and self.flown_this_session:
                take_break(self.cfg.break_s)
            if trial.human and self.cfg.confirm_start:
                self._ask_or_stop(trial, f"{label} ({trial.episodes} episodes): press Enter to start ", self.ask or terminal)
            self._fly(trial, pilot if trial.human else make_pilot("noop", pilot.task), physio if trial.human else None)
            self.flown_this_session = True
        if trial.tlx and not self.state.done(trial):
            print(f"NASA-TLX for {label}:")
            ask, answered_by = self._tlx_answerer(trial)
            answers = self._ask_or_stop(trial, None, lambda _: ask_tlx(ask, self.cfg.tlx.pairwise, seed=trial.seed))
            write_json_atomic(self.state.trial_folder(trial) / "tlx.json",
                              {**answers.to_dict(), "source": self.source, "answered_by": answered_by})
        self.state.save()

    def _tlx_answerer(self, trial: Trial) -> tuple[Ask, dict]:
        """Who answers the trial's TLX: the session's `ask` if one was given, the model for a simulated participant, else the person."""
        if self.ask is not None:
            return self.ask, {"by": "script"}
        if self.source == "simulated":
            model = SimulatedAnswers(trial.seed + participant_index(self.cfg.participant))
            return model, model.describe()
        return terminal, {"by": "person"}

    def _ask_or_stop(self, trial: Trial, prompt: str | None, ask):
        """`ask(prompt)`, with the end of input (Ctrl-D, a closed stdin) as one line saying how to go on."""
        try:
            return ask(prompt)
        except EOFError:
            raise BlendbenchError(
                f"input ended (Ctrl-D or no terminal) during trial {trial.name}'s questions: every trial flown is saved; "
                f"`blendbench-study run participant={self.cfg.participant}` asks them again"
            ) from None

    def _env(self, trial: Trial, windowed: bool) -> SharedLunarLander:
        return SharedLunarLander.from_config(self.env_config, trial.arbitrator, self.copilot.view, "rgb_array" if windowed else None)

    def _live_signals(self, env: SharedLunarLander) -> list[LiveSignal]:
        """The recorded physiology channels the trial's arbitrator reads live (adaptive's `workload: HR`), bound to its core."""
        streams = OmegaConf.to_container(self.cfg.physio.streams, resolve=True)
        return bind_live_signals(env.core, streams, self.cfg.physio.resolve_timeout_s)

    def _fly(self, trial: Trial, pilot: Pilot, physio: PhysioRecorder | None) -> None:
        """Fly the trial's episodes (the keyboard pilot in its window) and write the recording."""
        env = self._env(trial, windowed=hasattr(pilot, "attach"))
        if hasattr(pilot, "attach"):
            pilot.attach(env, f"{self.cfg.participant} {trial.name}")
        stamped = StampedPilot(pilot, participant_index(self.cfg.participant))
        signals = self._live_signals(env) if physio is not None else []
        started = stamp()
        if physio is not None:
            physio.start()
        try:
            episodes = []
            for seed in _progress(episode_seeds(trial.seed, trial.episodes), f"{self.cfg.participant} {trial.name}", self.cfg.progress):
                episode = run_episode(env, stamped, self.copilot, seed)
                episodes.append(RecordedEpisode.stamped(episode, stamped.stamps))
                if hasattr(pilot, "episode_over"):
                    pilot.episode_over(episode.outcome, episode.on_pad)  # the person sees how it ended
        finally:
            streams = physio.stop() if physio is not None else []
            if hasattr(pilot, "close"):
                pilot.close()
            for signal in signals:
                signal.close()
            env.close()
        self.real_time = pilot.real_time.describe() if hasattr(pilot, "real_time") else None
        for stream in streams:
            if not len(stream.timestamps):
                print(f"warning: physiology stream {stream.name!r} sent nothing during {trial.name}: check the sensor")
        self._write(trial, episodes, streams, started, stamp())

    def _write(self, trial: Trial, episodes: list[RecordedEpisode], streams: list[StreamRecording],
               started: tuple[float, float], ended: tuple[float, float]) -> None:
        staging = self.state.folder / ".partial"
        shutil.rmtree(staging, ignore_errors=True)
        dataset_id = f"{self.cfg.participant}/{trial.dataset_name}"
        record = self._record(trial, streams, started, ended)
        folder = write_dataset(staging, dataset_id, episodes, self.env_config, record, self.source, self.cfg.experimenter)
        if streams:
            (folder / "physio").mkdir()
            for stream in streams:
                stream.write_csv(folder / "physio")
        folder.replace(self.state.trial_folder(trial))
        shutil.rmtree(staging)

    def _record(self, trial: Trial, streams: list[StreamRecording], started, ended) -> dict[str, Any]:
        """What the trial was, for the dataset's metadata."""
        return {
            "participant": self.cfg.participant,
            "position": self.state.position(trial),
            "trial": trial.to_dict(),
            "pilot": self.pilot_config if trial.human else {"name": "noop"},
            "copilot": {"name": getattr(self.copilot, "name", "copilot"), "metadata": getattr(self.copilot, "metadata", None)},
            "env": self.env_config,
            "started": {"wall_time": started[0], "lsl_time": started[1]},
            "ended": {"wall_time": ended[0], "lsl_time": ended[1]},
            "physio": [s.describe() for s in streams],
            "real_time": self.real_time,  # the keyboard window's frame rate against real time (pilots/real_time.py)
            "blendbench_version": __version__,
        }


def recording_source(pilot: str, setting: str) -> str:
    """`human` for the keyboard pilot, `simulated` for any other; `setting` may only force `simulated` (a scripted keyboard)."""
    if setting not in ("auto", "simulated"):
        raise BlendbenchError(f"source={setting!r} is not allowed: auto (human for pilot=keyboard) or simulated")
    return "human" if pilot == HUMAN_PILOT and setting == "auto" else "simulated"


def take_break(seconds: float) -> None:
    """Wait `seconds`, showing the time left (the paper: 5 minutes, for the physiology to return to rest)."""
    end = time.monotonic() + seconds
    while (left := end - time.monotonic()) > 0:
        print(f"\rbreak: {left:4.0f} s left ", end="", flush=True)
        time.sleep(min(1.0, left))
    if seconds > 0:
        print("\rbreak over.          ")


def _progress(seeds: list[int], description: str, show: bool):
    from tqdm import tqdm

    return tqdm(seeds, desc=description, unit="episode", disable=not show)


def run_session(cfg: DictConfig, study_dir: Path, copilot: QCopilot | None = None, ask: Ask | None = None) -> ParticipantState:
    """Run (or resume) `cfg.participant`'s session in `study_dir`; the copilot defaults to `cfg.copilot`'s.

    `ask` answers every question (tests script it); None: the person at the
    terminal, or for a simulated participant the seeded TLX model. A second
    session of the participant while this one runs is refused (`session_lock.py`).
    """
    with held(study_dir / cfg.participant, cfg.participant):
        if copilot is None:
            from blendbench.copilots.common.loading import load_copilot

            copilot = load_copilot(cfg.copilot, cfg.env.name)
        session = Session(cfg, study_dir, copilot, ask)
        session.run()
    return session.state
