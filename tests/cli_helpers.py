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
