"""The published leaderboard: pooling seeds, the generated README and plots, from a real (tiny) sweep."""

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from blendbench.evaluation.pooling import pool


def test_pooling_two_seeds_equals_the_statistics_of_all_their_episodes():
    rng = np.random.default_rng(0)
    a, b = rng.normal(10, 3, 100), rng.normal(14, 5, 60)
    rows = [{"seed": "0", "episodes": "100", "last_n": "", "reward_mean": repr(float(a.mean())), "reward_std": repr(float(a.std(ddof=1)))},
            {"seed": "1", "episodes": "60", "last_n": "", "reward_mean": repr(float(b.mean())), "reward_std": repr(float(b.std(ddof=1)))}]
    both = np.concatenate([a, b])
    pooled = pool(rows, "reward")
    assert pooled.mean == pytest.approx(both.mean()) and pooled.std == pytest.approx(both.std(ddof=1))
    assert pooled.ci_high - pooled.mean == pytest.approx(1.96 * both.std(ddof=1) / math.sqrt(160))
    assert pooled.episodes == 160 and pooled.seeds == ("0", "1")


def test_pooled_rate_intervals_stay_in_0_1():
    rows = [{"seed": "0", "episodes": "5", "last_n": "", "crash_rate": "1", "crash_rate_std": "0"},
            {"seed": "1", "episodes": "5", "last_n": "", "crash_rate": "0.8", "crash_rate_std": "0.447"}]
    pooled = pool(rows, "crash_rate")
    assert 0.0 <= pooled.ci_low <= pooled.mean <= pooled.ci_high <= 1.0


def test_publish_runs_the_sweep_and_renders_tables_and_plots(tmp_path):
    out = tmp_path / "boards"
    done = subprocess.run([str(Path(sys.executable).with_name("blendbench-publish")), "--out", str(out), "--episodes", "1",
                           "--seeds", "0,1", "--pilots", "laggy"], capture_output=True, text=True, timeout=600, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    readme = (out / "README.md").read_text()
    assert "## pilot = laggy" in readme and "![laggy: metrics against β](lunarlander-laggy.png)" in readme
    for label in ["| bl |", "| ai |", "| hoai |", "| abeta beta=0.1 |", "| abeta beta=0.9 |", "| qblend alpha=0 |", "| qblend alpha=1 |"]:
        assert label in readme, label
    assert (out / "lunarlander-laggy.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    again = subprocess.run([str(Path(sys.executable).with_name("blendbench-publish")), "--out", str(out), "--render-only"],
                           capture_output=True, text=True, timeout=120)
    assert again.returncode == 0 and (out / "README.md").read_text() == readme


def test_render_only_without_a_leaderboard_is_one_line(tmp_path):
    done = subprocess.run([str(Path(sys.executable).with_name("blendbench-publish")), "--out", str(tmp_path), "--render-only"],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and done.stderr.count("\n") == 1 and "no rows" in done.stderr
