"""Running the real `blendbench` command line in a subprocess."""

import os
import subprocess
import sys
from pathlib import Path

BIN = Path(sys.executable).parent


def run_cli(*args, cwd, command="blendbench", env_extra=None, timeout=600):
    env = {**os.environ, "SDL_VIDEODRIVER": "dummy", "HYDRA_FULL_ERROR": "", **(env_extra or {})}
    env.pop("HYDRA_FULL_ERROR")
    return subprocess.run(
        [str(BIN / command), *args, "progress=false", "hydra.run.dir=" + str(Path(cwd, "outputs")), "hydra.sweep.dir=" + str(Path(cwd, "multirun"))],
        cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout,
    )


def run_plain(*args, cwd, state, command="blendbench", env_extra=None, timeout=600):
    """The command as a user types it: Hydra's own folders where blendbench puts them (`state` is XDG_STATE_HOME)."""
    env = {**os.environ, "SDL_VIDEODRIVER": "dummy", "XDG_STATE_HOME": str(state), **(env_extra or {})}
    env.pop("HYDRA_FULL_ERROR", None)
    env.pop("BLENDBENCH_RUNS_DIR", None)
    return subprocess.run([str(BIN / command), *args], cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
