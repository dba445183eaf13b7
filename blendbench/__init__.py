"""blendbench: a benchmark suite for shared control between a human pilot and an AI copilot."""

__version__ = "0.1.0"

import blendbench.envs  # noqa: E402,F401  (registers the gymnasium and PettingZoo ids)


def _register_resolvers() -> None:
    """`${seed_suffix:${seed}}` in conf/train.yaml's `out`: '' for training seed 0, `_seed<k>` otherwise (blendbench/assets)."""
    from omegaconf import OmegaConf

    from blendbench.assets import seed_suffix

    OmegaConf.register_new_resolver("seed_suffix", seed_suffix, replace=True)


_register_resolvers()
