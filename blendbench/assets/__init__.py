"""The shipped checkpoints: `<name>[_seed<k>]_copilot.{pt,json,csv,state.pt}` (and the trained pilot's)."""


def seed_suffix(seed: int | str) -> str:
    """How a training seed shows in a shipped file's name: '' for seed 0 (the original file), else `_seed<k>`."""
    return "" if int(seed) == 0 else f"_seed{int(seed)}"
