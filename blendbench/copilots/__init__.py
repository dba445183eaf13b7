"""Copilots: the paper's DDQN, its checkpoints and numpy Q-values (`Copilot`), and its torchrl training (`ddqn`)."""

from blendbench.copilots.copilot import Copilot

__all__ = ["Copilot"]
