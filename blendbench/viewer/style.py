"""How a recording looks: the names and colours of actions, of who was in control, of conditions."""

from __future__ import annotations

import numpy as np

from blendbench.arbitrators import SOURCES

ACTION_NAMES = ("none", "left", "right", "main", "main+left", "main+right")  # a = 3*main + steer
ACTION_COLORS = np.array([0x9E9E9EFF, 0x42A5F5FF, 0xEF5350FF, 0xFFCA28FF, 0x26A69AFF, 0xAB47BCFF], dtype=np.uint32)
CONTROL_STATES = SOURCES  # whose proposal the rule executed (or a blend of both), whether or not the two agreed
CONTROL_COLORS = np.array([0x1E88E5FF, 0xFB8C00FF, 0x8E24AAFF], dtype=np.uint32)  # pilot, copilot, blend
CONDITION_COLORS = (0x00BCD4FF, 0xFF7043FF, 0x9CCC65FF, 0xF06292FF, 0xFFEE58FF, 0x7E57C2FF, 0x26A69AFF, 0xBDBDBDFF)
TERRAIN_COLOR = 0xD7CCC8FF
PAD_COLOR = 0xFFD600FF
TARGET_COLOR = 0x66BB6AFF
COMMAND_NAMES = ("main", "lateral")  # a continuous command's two values
COMMAND_COLORS = {"pilot": (0x1E88E5FF, 0x90CAF9FF), "copilot": (0xFB8C00FF, 0xFFCC80FF), "executed": (0x212121FF, 0x9E9E9EFF)}  # main, lateral


def condition_color(index: int) -> int:
    """The colour of a run's `index`-th condition: its lander, path and reward lines."""
    return CONDITION_COLORS[index % len(CONDITION_COLORS)]
