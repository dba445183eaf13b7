"""Published rows name the commit that made them: `blendbench-publish`'s sweeps refuse a checkout with uncommitted changes."""

import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
PUBLISH = "from blendbench.cli.publish import main; main()"


def test_the_sweeps_refuse_uncommitted_code_in_one_line(tmp_path):
    clone = tmp_path / "clone"
    subprocess.run(["git", "clone", "--quiet", str(REPO), str(clone)], check=True)
    tasks = clone / "blendbench" / "tasks.py"
    tasks.write_text(tasks.read_text() + "\n# an uncommitted change\n")
    env = {**os.environ, "PYTHONPATH": str(clone)}  # the clone's blendbench, not the installed one
    done = subprocess.run([sys.executable, "-c", PUBLISH, "--env", "lunarreacher", "--episodes", "1", "--out", str(tmp_path / "boards")],
                          cwd=clone, env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 2
    assert done.stderr.count("\n") == 1 and "uncommitted changes" in done.stderr and "--allow-dirty" in done.stderr
    assert not (tmp_path / "boards").exists()  # refused before any sweep
