"""Where the shipped checkpoints live: `blendbench/assets/<name>[_seed<k>]_copilot.pt`, DDQN's and SAC's alike."""

from __future__ import annotations

from pathlib import Path

from blendbench.assets import seed_suffix

ASSETS = Path(__file__).resolve().parents[2] / "assets"


def shipped_checkpoint(name: str, seed: int = 0) -> Path:
    """The shipped checkpoint of copilot `name` trained with `seed`: `blendbench/assets/<name>[_seed<k>]_copilot.pt`."""
    return ASSETS / f"{name}{seed_suffix(seed)}_copilot.pt"
