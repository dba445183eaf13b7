"""`blendbench-publish`'s old import path, kept for one release: its entry point is now `blendbench.cli.publish`.

`render` is `reports.sections.render`; `main` loads `blendbench.cli.publish` on first
use, by name (`importlib`), because `cli` imports `reports` and a static import back
would be a cycle between the two (tests/test_layers.py).
"""

from __future__ import annotations

import importlib

from blendbench.reports.sections import render

__all__ = ["main", "render"]


def main(argv: list[str] | None = None) -> None:
    """`blendbench.cli.publish.main`, for scripts that still name `blendbench.reports.publish:main`."""
    importlib.import_module("blendbench.cli.publish").main(argv)
