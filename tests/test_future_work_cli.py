"""The new pilots and arbitrators (surrogate, novice, ida, adaptive) and `blendbench-calibrate`, through the real commands."""

import csv
import subprocess

from omegaconf import OmegaConf

from blendbench.pilots import make_pilot
from cli_helpers import BIN, run_cli


def calibrate(*args, cwd):
    return subprocess.run([str(BIN / "blendbench-calibrate"), *args], cwd=cwd, capture_output=True, text=True, timeout=300)


def test_ida_and_adaptive_fly_the_surrogate_and_novice_pilots(tmp_path):
    out = run_cli("-m", "+arbitrator=ida,adaptive", "pilot=surrogate,novice", "episodes=3", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    with open(tmp_path / "results" / "lunarlander.csv", newline="") as f:
        board = list(csv.DictReader(f))
    assert sorted((r["arbitrator"], r["pilot"]) for r in board) == [
        ("adaptive", "novice"), ("adaptive", "surrogate"), ("ida", "novice"), ("ida", "surrogate")]
    assert {r["params"] for r in board if r["arbitrator"] == "ida"} == {"margin=0.99"}


def test_a_live_signal_that_nothing_binds_is_one_line(tmp_path):
    out = run_cli("+arbitrator=adaptive", "arbitrator.workload=HR", "episodes=2", cwd=tmp_path)
    assert out.returncode == 2 and len(out.stderr.strip().splitlines()) == 1
    assert "reads the live signal 'HR', which nothing bound" in out.stderr


def test_calibrate_writes_a_pilot_yaml_that_loads_and_refuses_bad_settings(tmp_path):
    out = calibrate("pilot=novice", "target=paper_bl1", "grid=tiny", "episodes=10", f"out={tmp_path / 'fitted.yaml'}", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    text = (tmp_path / "fitted.yaml").read_text()
    assert "# A novice pilot, fitted by: blendbench-calibrate pilot=novice target=paper_bl1 grid=tiny" in text
    config = OmegaConf.to_container(OmegaConf.load(tmp_path / "fitted.yaml"))
    pilot = make_pilot(config)
    assert config["name"] == "novice" and pilot.persistence == 0.9 and config["main_threshold"] in (0.0, 0.5)
    bad = calibrate("target=nowhere", cwd=tmp_path)
    assert bad.returncode == 2 and "target=nowhere is neither paper_bl1 nor a study folder" in bad.stderr
