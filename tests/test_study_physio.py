"""Physiology over Lab Streaming Layer, for real on this machine: the simulator, the recorder, a session's streams."""

import subprocess
import sys
import threading
import time
import uuid
from pathlib import Path

import numpy as np
import pylsl
import pytest

from blendbench.errors import BlendbenchError
from blendbench.study.physio import PhysioRecorder, read_csv
from blendbench.study.physio_sim import publish
from blendbench.study.recording import read_dataset
from blendbench.study.session import run_session
from test_study_support import LinearCopilot, answers, study_config

BIN = Path(sys.executable).parent


def unique_name():
    """Streams are visible machine-wide: a name of its own keeps this test off anyone else's."""
    return f"blendbench-test-{uuid.uuid4().hex[:8]}"


@pytest.fixture
def stream():
    """A synthetic stream published from a thread of this process, at 1000 Hz."""
    name, stop = unique_name(), threading.Event()
    thread = threading.Thread(target=publish, kwargs={"name": name, "rate": 1000.0, "stop": stop}, daemon=True)
    thread.start()
    yield name
    stop.set()
    thread.join()


def test_the_simulator_command_publishes_hr_hrv_rr_that_the_recorder_reads_in_local_lsl_time():
    name = unique_name()
    sim = subprocess.Popen([str(BIN / "blendbench-physio-sim"), "--name", name, "--rate", "50", "--seconds", "20"],
                           stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        assert "publishing" in sim.stdout.readline()
        recorder = PhysioRecorder([{"name": name, "type": "Physio"}], resolve_timeout_s=10)
        recorder.start()
        start = pylsl.local_clock()
        time.sleep(1.0)
        [recording] = recorder.stop()
        end = pylsl.local_clock()
        recorder.close()
    finally:
        sim.terminate()
        sim.wait(timeout=10)
    assert recording.labels == ["HR", "HRV", "RR"] and recording.name == name
    assert 35 <= len(recording.timestamps) <= 65, len(recording.timestamps)  # 50 Hz for 1 s
    assert start - 0.1 <= recording.timestamps[0] and recording.timestamps[-1] <= end + 0.2
    assert np.all(np.diff(recording.timestamps) > 0)
    hr, hrv, rr = recording.values.T
    assert 40 < hr.mean() < 120 and 10 < hrv.mean() < 100 and 5 < rr.mean() < 30


def test_a_session_records_the_stream_beside_the_steps_of_each_trial_a_person_flies(tmp_path, stream):
    run_session(study_config("participant=S01", f"physio.streams=[{{name: {stream}}}]"), tmp_path, LinearCopilot(), ask=answers())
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
        assert np.any((times >= first) & (times <= last))  # and beside its steps


def test_a_stream_that_is_not_there_is_a_one_line_error():
    with pytest.raises(BlendbenchError, match="no LSL stream with name='nobody-.*' found within 0.3 s"):
        PhysioRecorder([{"name": f"nobody-{uuid.uuid4().hex}"}], resolve_timeout_s=0.3)
    with pytest.raises(BlendbenchError, match="name it by one or more of name, type, source_id"):
        PhysioRecorder([{"colour": "red"}])
