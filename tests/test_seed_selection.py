"""`copilot.seed=k` loads the shipped checkpoint of training seed k, `<name>_seed<k>_copilot.pt`, or says which exist."""

import pytest

from blendbench.copilots.common.checkpoints import ASSETS, shipped_checkpoint
from blendbench.copilots.ddqn.copilot import Copilot
from blendbench.errors import BlendbenchError


@pytest.mark.parametrize("seed", [0, 1, 4])
def test_copilot_seed_loads_that_training_seeds_file(seed):
    copilot = Copilot.from_config({"name": "paper", "observation": "paper", "checkpoint": None, "seed": seed})
    assert copilot.checkpoint == shipped_checkpoint("paper", seed)
    assert copilot.checkpoint.name == ("paper_copilot.pt" if seed == 0 else f"paper_seed{seed}_copilot.pt")
    assert copilot.metadata["seed"] == seed  # the file's own record of the seed it was trained with


def test_an_unshipped_seed_is_a_one_line_error_naming_the_shipped_ones():
    shipped = sorted(p.name for p in ASSETS.glob("reddy_noop*_copilot.pt"))
    with pytest.raises(BlendbenchError, match="copilot.seed=9: no shipped checkpoint reddy_noop_seed9_copilot.pt") as error:
        Copilot.from_config({"name": "reddy_noop", "observation": "reddy", "checkpoint": None, "seed": 9})
    assert "\n" not in str(error.value) and all(name in str(error.value) for name in shipped)
