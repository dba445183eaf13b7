"""Every entry point and what belongs to it alone: its checks, `--help`, Hydra's errors, run folders, the console table.

| module | what |
|---|---|
| `commands` | `blendbench` (evaluate) and `blendbench-train`: the Hydra entry points |
| `help`, `preflight`, `run_settings`, `unused_settings`, `hydra_errors` | answering `--help`; every job composed and checked before Hydra runs |
| `run_dirs` | Hydra's folders in the user's state folder, removed when a run is refused |
| `table`, `console` | the table a run prints |
| `calibrate`, `study`, `view` | `blendbench-calibrate`, `blendbench-study`, `blendbench-view` |
| `publish`, `compare` | `blendbench-publish`, `blendbench-compare`: their argparse (their work is in `blendbench.reports`) |

`evaluate` and `train` load
on first use, so importing this package costs nothing.
"""


def __getattr__(name: str):
    """`blendbench.cli.evaluate` / `.train` / `.trainer_of`: the console scripts' old import path, kept working."""
    if name in ("evaluate", "train", "trainer_of"):
        from blendbench.cli import commands

        return getattr(commands, name)
    raise AttributeError(f"module 'blendbench.cli' has no attribute {name!r}")
