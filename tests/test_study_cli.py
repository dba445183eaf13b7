"""`blendbench-study` (run, analyze, clone) and the recorded pilot in `blendbench`, as commands in subprocesses.

The copilot is the real network class with random weights: the tests do not depend on the shipped checkpoint.
"""

import os
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from blendbench.networks.checkpoint import save_checkpoint
from blendbench.networks.network import make_network
from blendbench.study.recording import read_dataset
from test_study_support import FAST

BIN = Path(sys.executable).parent


def command(name, *args, cwd, stdin=""):
    env = {**os.environ, "SDL_VIDEODRIVER": "dummy"}
    return subprocess.run([str(BIN / name), *args], cwd=cwd, env=env, input=stdin, capture_output=True, text=True, timeout=300)


@pytest.fixture(scope="module")
def ran(tmp_path_factory):
    """`blendbench-study run` for one simulated participant, the TLX answered on stdin."""
    cwd = tmp_path_factory.mktemp("cli")
    torch.manual_seed(0)
    save_checkpoint(cwd / "copilot.pt", make_network(7).state_dict(), {"name": "random", "note": "untrained, for tests"})
    out = command("blendbench-study", "run", "participant=S01", *FAST, "copilot.checkpoint=copilot.pt", cwd=cwd, stdin="50\n" * 36)
    return cwd, out


def test_run_flies_every_trial_and_keeps_each_sessions_config(ran):
    cwd, out = ran
    assert out.returncode == 0, out.stderr
    assert "S01: every trial done" in out.stdout
    assert len(list((cwd / "study" / "S01").glob("*-v0"))) == 8
    [config] = (cwd / "study" / "S01" / "sessions").glob("*/.hydra/config.yaml")
    assert "participant: S01" in config.read_text()
    metadata, _ = read_dataset(cwd / "study" / "S01" / "A0_3-v0")
    assert metadata["source"] == "simulated" and metadata["blendbench"]["copilot"]["metadata"]["note"] == "untrained, for tests"


def test_analyze_and_clone_work_on_the_study_folder(ran):
    cwd, _ = ran
    out = command("blendbench-study", "analyze", "study", "--last-n", "2", cwd=cwd)
    assert out.returncode == 0, out.stderr
    assert "## Table I" in out.stdout and (cwd / "study" / "analysis" / "report.md").is_file()
    assert "trials read" in out.stderr and "drawing the figures" in out.stderr and "trials read" not in out.stdout  # progress, apart
    out = command("blendbench-study", "clone", "study/S01/BL1-v0", "--out", "clone.pt", "--epochs", "2", cwd=cwd)
    assert out.returncode == 0, out.stderr
    assert (cwd / "clone.pt").is_file() and "held-out accuracy" in out.stdout


def test_blendbench_with_the_recorded_pilot_names_the_seed_its_recording_needs(ran):
    cwd, _ = ran  # replaying on the right seed: tests/test_study_pilots.py
    seed = read_dataset(cwd / "study" / "S01" / "BL1-v0")[0]["blendbench"]["trial"]["seed"]
    out = command("blendbench", "pilot=recorded", "pilot.dataset=study/S01/BL1-v0", "+arbitrator=bl", "episodes=2", "seed=1",
                  "leaderboard.write=false", "progress=false", "copilot.checkpoint=copilot.pt", "hydra.run.dir=outputs", cwd=cwd)
    assert out.returncode == 2 and f"run with seed={seed}" in out.stderr and len(out.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize(
    "args, message",
    [
        (["run"], "which participant? blendbench-study run participant=P01"),
        (["run", "participant=alice"], "participant='alice' is not allowed"),
        (["analyze", "nowhere"], "no participants in nowhere"),
        (["clone", "nowhere", "--out", "x.pt"], "no trial recording at nowhere"),
    ],
)
def test_bad_input_is_one_line_and_exit_status_2(tmp_path, args, message):
    out = command("blendbench-study", *args, cwd=tmp_path)
    assert out.returncode == 2 and out.stderr.strip().startswith(f"blendbench-study: error: {message}"), out.stderr
    assert len(out.stderr.strip().splitlines()) == 1, out.stderr
    assert not (tmp_path / "study").exists()
