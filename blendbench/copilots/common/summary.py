"""The lines a training run ends with (DDQN's and SAC's alike): why it stopped, the files it wrote, and the
`blendbench` command line that evaluates them."""

from __future__ import annotations

import math
import shlex
from collections.abc import Mapping
from pathlib import Path

from blendbench.tasks import LANDER, get_task


def training_summary(result, out: Path, suffixes: tuple[str, ...], values: Mapping, collected: str = "") -> str:
    """Three lines: how the run ended (`result`: a DDQN or SAC result; how its batches were `collected`, where it says),
    its files (`out` with `suffixes`), the evaluate command."""
    files = ", ".join(str(out.with_suffix(suffix)) for suffix in suffixes)
    return "\n".join(
        [
            f"training: {_ending(result, values.get('target_mean'))} after {result.episodes:,} episodes and "
            f"{result.env_steps:,} env steps ({result.wall_s:.1f} s); weights kept: {result.weights}"
            + (f"; batches collected {collected}" if collected else ""),
            f"files: {files}",
            f"evaluate them: {evaluate_command(out, values)}",
        ]
    )


def _ending(result, target: float | None) -> str:
    mean = "no episode finished" if math.isnan(result.mean100) else f"100-episode mean {result.mean100:.1f}"
    if result.reached_criterion:
        return f"criterion met ({mean} >= {target})"
    if target is None:
        return f"no criterion, stopped at {result.stopped} ({mean})"
    return f"criterion NOT met ({mean} < {target}), stopped at {result.stopped}"


def evaluate_command(out: Path, values: Mapping) -> str:
    """The `blendbench` command line that flies the checkpoint `out` in the part it was trained for.

    A copilot (the goal-blind views) is `copilot.checkpoint=`, with its task and,
    for Reddy's, its copilot config and pilot; an agent that sees the goal (the
    `full` view) is the trained pilot (`pilot.checkpoint=`) or, continuous, IDA's
    expert (`+arbitrator=ida arbitrator.expert=`).
    """
    task = get_task(values.get("task", LANDER.name))
    args = ["blendbench"] + ([f"env={task.name}"] if task != LANDER else [])
    view = values.get("observation", "paper")
    if view == "full" and task.continuous:
        args += ["+arbitrator=ida", f"arbitrator.expert={out}"]
    elif view == "full":
        args += ["pilot=trained", f"pilot.checkpoint={out}"]
    else:
        if view == "reddy":
            args += [f"copilot={values['name']}", f"pilot={values['pilot']['name']}"]
        args += [f"copilot.checkpoint={out}"]
    return shlex.join(args)
