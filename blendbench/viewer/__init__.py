"""Rerun recordings of episodes, and the viewer layout made for reading arbitration (docs/viewer.md).

`recording` opens a run's recording as `logger=` configures it; `recorder.RerunRecorder`
logs Episodes; `blueprint` is the layout; the `blendbench-view` command is `blendbench.cli.view`.
"""

from blendbench.viewer.recording import recording

__all__ = ["recording"]
