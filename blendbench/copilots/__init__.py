"""The DDQN agents: the paper's copilot, Reddy et al.'s copilots and the trained pilot's network.

Their checkpoints, numpy Q-values (`Copilot`) and torchrl training (`ddqn`).
"""

from blendbench.copilots.copilot import Copilot

__all__ = ["Copilot"]
