"""Deprecated: the continuous copilot and expert now live in `blendbench.copilots.sac.actor`; this module goes in the next release."""

from blendbench.copilots.sac.actor import ContinuousCopilot, ContinuousExpert, shipped_continuous_checkpoint, shipped_continuous_expert  # noqa: F401
