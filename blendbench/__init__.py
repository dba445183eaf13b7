"""blendbench: a benchmark suite for shared control between a human pilot and an AI copilot."""

__version__ = "0.1.0"

import blendbench.envs  # noqa: E402,F401  (registers the gymnasium and PettingZoo ids)
