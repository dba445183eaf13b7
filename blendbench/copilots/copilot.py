"""Deprecated: `Copilot` now lives in `blendbench.copilots.ddqn.copilot`; this module goes in the next release."""

from blendbench.copilots.ddqn.copilot import SHIPPED, Copilot, shipped_checkpoint  # noqa: F401
