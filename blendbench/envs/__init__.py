"""The tasks' physics and the one shared-control step.

`lunar_lander.py` (the modified Lander: gymnasium's world, reset and rendering), `lunar_reacher.py`
(the Lunar Reacher: a target in the sky), `landers.py` (each task's lander),
`lander_step.py` (blendbench's own batched step, held equal to gymnasium's),
`core.py` (N lanes: arbitration and stepping), `shared_control.py` (the
PettingZoo env: the core with one lane), `observations.py` (the copilot's views).
"""

from blendbench.envs.lunar_lander import N_ACTIONS, NO_INPUT, BlendLunarLander, split_action
from blendbench.envs.registration import LANDER_ID, SHARED_ID, register_envs

__all__ = ["N_ACTIONS", "NO_INPUT", "BlendLunarLander", "split_action", "LANDER_ID", "SHARED_ID", "register_envs"]

register_envs()
