"""The 2D world as a recording draws it: gymnasium's lander hull and legs, the pad's flags or the target, the path.

Every shape is in the observation's normalised coordinates (x from -1 to 1 across the screen,
y = 0 at landing height), like `Episode.states`, `.terrain` and `.pad_bounds`, so hovering in
the viewer shows the numbers the pilot saw. The static transform `TO_METRES`, logged at
/world, scales them to metres: the lander keeps its proportions as it turns.
"""

from __future__ import annotations

import numpy as np
import rerun as rr
from gymnasium.envs.box2d.lunar_lander import LANDER_POLY, LEG_AWAY, LEG_DOWN, SCALE, VIEWPORT_H, VIEWPORT_W

METRES_PER_UNIT = np.array([VIEWPORT_W / SCALE / 2, VIEWPORT_H / SCALE / 2])
# Rerun's 2D views draw y downwards; the negative y scale puts the sky on top.
TO_METRES = rr.Transform3D(scale=[METRES_PER_UNIT[0], -METRES_PER_UNIT[1], 1.0])

_HIP = 12  # where a leg leaves the hull's bottom edge, in gymnasium's pixels from the centre
_FOOT_L, _HIP_L, _HIP_R, _FOOT_R = (-LEG_AWAY, -LEG_DOWN), (-_HIP, -10), (_HIP, -10), (LEG_AWAY, -LEG_DOWN)
# One polyline through the left leg, around the hull, down the right leg and back along the bottom edge.
_OUTLINE_M = np.array([_FOOT_L, _HIP_L, *LANDER_POLY[2::-1], *LANDER_POLY[:2:-1], _HIP_R, _FOOT_R, _HIP_R, _HIP_L]) / SCALE
_FLAG_POLE_M, _FLAG_W_M, _FLAG_H_M = 50 / SCALE, 25 / SCALE, 10 / SCALE


def lander_outlines(states: np.ndarray) -> np.ndarray:
    """(N, 12, 2): the lander's hull and legs (at rest) at each state, turned by its angle."""
    cos, sin = np.cos(states[:, 4:5]), np.sin(states[:, 4:5])
    x, y = _OUTLINE_M[:, 0], _OUTLINE_M[:, 1]
    turned = np.stack([cos * x - sin * y, sin * x + cos * y], axis=-1)
    return turned / METRES_PER_UNIT + states[:, None, :2]


def path_segments(states: np.ndarray) -> np.ndarray:
    """(N - 1, 2, 2): the line from each state's position to the next one's."""
    return np.stack([states[:-1, :2], states[1:, :2]], axis=1)


def pad_flags(terrain: np.ndarray, pad_bounds: tuple[float, float]) -> np.ndarray:
    """(2, 4, 2): gymnasium's two flags, each a pole on the ground with a pennant at its top."""
    w, h = _FLAG_W_M / METRES_PER_UNIT[0], _FLAG_H_M / METRES_PER_UNIT[1]
    flags = []
    for x in pad_bounds:
        ground = np.interp(x, terrain[:, 0], terrain[:, 1])
        top = ground + _FLAG_POLE_M / METRES_PER_UNIT[1]
        flags.append([(x, ground), (x, top), (x + w, top - h / 2), (x, top - h)])
    return np.array(flags)


def target_circle(center, radius, points: int = 64) -> np.ndarray:
    """(points + 1, 2): the reacher's target, a closed polyline around `center` (normalised x, y).

    `radius` is (in x units, in y units) (`BlendLunarReacher.radius_in_obs`): the axes are scaled
    differently, so this ellipse in normalised coordinates is a circle in metres.
    """
    theta = np.linspace(0.0, 2.0 * np.pi, points + 1)
    return np.stack([center[0] + radius[0] * np.cos(theta), center[1] + radius[1] * np.sin(theta)], axis=1)
