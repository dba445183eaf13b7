"""`--help` of every command: what it does, its common command lines, and only the config groups that apply."""

import pytest

from cli_helpers import run_plain

COMMANDS = {
    ("blendbench", "--help"): ["Evaluate shared control", "blendbench +arbitrator=abeta beta=0.5 pilot=laggy", "+arbitrator  abeta, adaptive, ai, bl, blend, hoai, ida, qblend",
                               "pilot        cloned, keyboard, laggy", "comparison   continuous, paper, published, table1, and <task>", "seed=0", "lanes=16",
                               "hydra/launcher=joblib", "/state/blendbench/runs/"],
    ("blendbench-train", "-h"): ["Train a DDQN agent", "blendbench-train agent=reddy_laggy", "agent        lander_continuous_copilot, lander_continuous_expert, paper_copilot",
                                 "max_env_steps=1500000"],
    ("blendbench-study", "run", "--help"): ["participant's session", "participant=S01 pilot=laggy break_s=0 confirm_start=false",
                                            "pilot        cloned, keyboard", "break_s=300", "sessions/"],
    ("blendbench-study", "--help"): ["commands:", "run participant=P01", "analyze STUDY_DIR", "common command lines:"],
    ("blendbench-study", "analyze", "--help"): ["Tables I-III"],
    ("blendbench-publish", "--help"): ["Regenerate the published leaderboard"],
    ("blendbench-view", "--help"): ["Open blendbench recordings"],
    ("blendbench-physio-sim", "--help"): ["synthetic physiological LSL stream"],
    ("blendbench-calibrate", "--help"): ["fit a simulated pilot", "pilot=novice target=paper_bl1"],
}
NOT_FOR_TRAINING = ["comparison", "logger", "+arbitrator", "is powered by Hydra"]


@pytest.mark.parametrize("args", list(COMMANDS), ids=[" ".join(a) for a in COMMANDS])
def test_help_says_what_the_command_does(tmp_path, args):
    out = run_plain(*args[1:], command=args[0], cwd=tmp_path, state=tmp_path / "state")
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("usage: "), out.stdout[:200]
    for expected in COMMANDS[args]:
        assert expected in out.stdout, (expected, out.stdout)
    assert "powered by Hydra" not in out.stdout
    if args[0] == "blendbench-train":
        assert not [word for word in NOT_FOR_TRAINING if word in out.stdout]
    assert list(tmp_path.iterdir()) == []


def test_blendbench_study_without_a_command_shows_the_usage_and_exits_2(tmp_path):
    out = run_plain(command="blendbench-study", cwd=tmp_path, state=tmp_path / "state")
    assert out.returncode == 2 and out.stderr.startswith("usage: blendbench-study COMMAND")
