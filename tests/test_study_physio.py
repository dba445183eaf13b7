"""Physiology over Lab Streaming Layer, for real on this machine: the simulator, the recorder, a session's streams."""

import time
import uuid

import numpy as np
import pylsl
import pytest

from blendbench.errors import BlendbenchError
from blendbench.study.physio import PhysioRecorder, read_csv
from blendbench.study.recording import read_dataset
from blendbench.study.session import run_session
from test_study_support import REAL_TIME, LinearCopilot, answers, simulator, study_config


def test_the_simulator_command_publishes_hr_hrv_rr_that_the_recorder_reads_in_local_lsl_time():
    with simulator(rate=50) as name:
        recorder = PhysioRecorder([{"name": name, "type": "Physio"}], resolve_timeout_s=10)
        recorder.start()
        start = pylsl.local_clock()
        time.sleep(1.0)
        [recording] = recorder.stop()
        end = pylsl.local_clock()
        recorder.close()
    assert recording.labels == ["HR", "HRV", "RR"] and recording.name == name
    assert 35 <= len(recording.timestamps) <= 65, len(recording.timestamps)  # 50 Hz for 1 s
    assert start - 0.1 <= recording.timestamps[0] and recording.timestamps[-1] <= end + 0.2
    assert np.all(np.diff(recording.timestamps) > 0)
    hr, hrv, rr = recording.values.T
    assert 40 < hr.mean() < 120 and 10 < hrv.mean() < 100 and 5 < rr.mean() < 30


def test_a_session_records_the_stream_beside_the_steps_of_each_trial_a_person_flies(tmp_path):
    # the keyboard pilot (no key pressed; so `source=simulated`) flies in real time, as a person would
    with simulator(rate=500) as name:
        cfg = study_config("participant=S01", *REAL_TIME, f"physio.streams=[{{name: {name}}}]")
        run_session(cfg, tmp_path, LinearCopilot(), ask=answers())
    folder = tmp_path / "S01"
    assert not (folder / "AI-v0" / "physio").exists()  # the copilot alone: nobody to measure
    for trial in ["training", "BL1", "HoAI", "A0_3", "A0_5", "A0_7", "BL2"]:
        metadata, episodes = read_dataset(folder / f"{trial}-v0")
        [described] = metadata["blendbench"]["physio"]
        times, channels = read_csv(folder / f"{trial}-v0" / "physio" / described["file"])
        assert described["samples"] == len(times) > 0 and sorted(channels) == ["HR", "HRV", "RR"]
        first, last = episodes[0].lsl_time[0], episodes[-1].lsl_time[-1]
        started, ended = metadata["blendbench"]["started"]["lsl_time"], metadata["blendbench"]["ended"]["lsl_time"]
        assert started <= first <= last <= ended
        assert times[0] >= started - 0.05 and times[-1] <= ended + 0.5  # recorded while the trial ran
        assert np.sum((times >= first) & (times <= last)) > 0.5 * 500 * (last - first)  # and beside its steps, at 500 Hz


def test_a_stream_that_is_not_there_is_a_one_line_error():
    with pytest.raises(BlendbenchError, match="no LSL stream with name='nobody-.*' found within 0.3 s"):
        PhysioRecorder([{"name": f"nobody-{uuid.uuid4().hex}"}], resolve_timeout_s=0.3)
    with pytest.raises(BlendbenchError, match="name it by one or more of name, type, source_id"):
        PhysioRecorder([{"colour": "red"}])


def test_two_streams_of_one_name_are_refused_with_the_candidates():
    name = f"twin-{uuid.uuid4().hex}"
    outlets = [pylsl.StreamOutlet(pylsl.StreamInfo(name, "Physio", 1, 10, pylsl.cf_float32, f"strap-{side}")) for side in "ab"]
    with pytest.raises(BlendbenchError, match=r"is ambiguous: 2 LSL streams match .*source_id='strap-a'.*; name the one") as err:
        PhysioRecorder([{"name": name}], resolve_timeout_s=5)
    assert "source_id='strap-b'" in str(err.value) and "\n" not in str(err.value)
    recorder = PhysioRecorder([{"name": name, "source_id": "strap-b"}], resolve_timeout_s=5)
    recorder.close()
    del outlets


ADAPTIVE_ON_HR = "{{name: {trial}, arbitrator: {{name: adaptive, workload: HR, workload_range: {range}, workload_gain: 2.0}}}}"


def test_adaptive_reads_its_workload_live_from_the_sessions_stream(tmp_path):
    # HR is about 80 bpm: on [0, 100] that is a high workload (β 0.7-0.9), on [100, 200] none (β at its floor, 0.1, whatever the
    # performance term: the gain of 2 outweighs it); only the steps before the first sample arrives fly the neutral β
    trials = ", ".join(ADAPTIVE_ON_HR.format(trial=t, range=r) for t, r in (("BUSY", "[0, 100]"), ("CALM", "[100, 200]")))
    with simulator(rate=100) as name:
        cfg = study_config("participant=S01", f"physio.streams=[{{name: {name}}}]", f"trials=[{trials}]")
        run_session(cfg, tmp_path, LinearCopilot(), ask=answers())
    share = {}
    for trial in ("BUSY", "CALM"):
        _, episodes = read_dataset(tmp_path / "S01" / f"{trial}-v0")
        sources = np.concatenate([e.episode.sources for e in episodes])
        share[trial] = float(np.mean(sources == 1))  # SOURCES.index("copilot")
    assert share["BUSY"] > 0.6 and share["CALM"] < 0.4, share


def test_a_live_signal_that_no_stream_has_is_one_line_before_flying(tmp_path):
    trial = ADAPTIVE_ON_HR.format(trial="BUSY", range="[0, 100]").replace("workload: HR", "workload: EDA")
    with simulator(rate=100) as name:
        cfg = study_config("participant=S01", f"physio.streams=[{{name: {name}}}]", f"trials=[{trial}]")
        with pytest.raises(BlendbenchError, match="reads the live signal 'EDA', but no physio stream has that channel"):
            run_session(cfg, tmp_path, LinearCopilot(), ask=answers())
    assert not (tmp_path / "S01" / "BUSY-v0").exists()
