"""Arbitrators: the rule that picks the executed action from the pilot's and the copilot's."""

from blendbench.arbitrators.base import BLEND, COPILOT, PILOT, SOURCES, Arbitrator, Decision
from blendbench.arbitrators.registry import arbitrator_registry, make_arbitrator, register_arbitrator
from blendbench.arbitrators.solo import SoloAI, SoloHuman
from blendbench.arbitrators.hoai import HumanOverride
from blendbench.arbitrators.abeta import ProbabilisticBlending
from blendbench.arbitrators.blend import LinearBlending
from blendbench.arbitrators.qblend import QValueBlending
from blendbench.arbitrators.adaptive import AdaptiveBlending

__all__ = [
    "Arbitrator", "Decision", "PILOT", "COPILOT", "BLEND", "SOURCES",
    "arbitrator_registry", "make_arbitrator", "register_arbitrator",
    "SoloHuman", "SoloAI", "HumanOverride", "ProbabilisticBlending", "LinearBlending", "QValueBlending", "AdaptiveBlending",
]
