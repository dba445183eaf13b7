"""A user's runs and the published results are apart: the README's first command, typed at the root of a fresh clone,
writes its board under the ignored `results/` and leaves `git status` clean (the published `leaderboards/` untouched)."""

import subprocess
from pathlib import Path

from cli_helpers import run_plain

REPO = Path(__file__).resolve().parents[1]


def _git(*args, cwd):
    return subprocess.run(["git", *args], cwd=cwd, capture_output=True, text=True, check=True).stdout


def test_the_readmes_first_command_in_a_fresh_clone_leaves_git_status_clean(tmp_path):
    clone = tmp_path / "clone"
    _git("clone", "--quiet", str(REPO), str(clone), cwd=tmp_path)
    done = run_plain("episodes=2", "last_n=2", "progress=false", cwd=clone, state=tmp_path / "state")
    assert done.returncode == 0, done.stderr
    assert (clone / "results" / "lunarlander.csv").is_file() and any((clone / "results" / "lunarlander-episodes").iterdir())
    assert _git("status", "--porcelain", "--untracked-files=all", cwd=clone) == ""
