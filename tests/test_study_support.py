"""Helpers for the study tests (no tests here): a stand-in copilot, a fast study config, scripted answers.

Every recording the study tests make comes from simulated pilots and says so
(`source: simulated`); none of it is a person's.
"""

from __future__ import annotations

import contextlib
import subprocess
import sys
import uuid
from pathlib import Path

import numpy as np
from hydra import compose, initialize_config_module

BIN = Path(sys.executable).parent
# the keyboard pilot with no key pressed, in real time (so trials last as long as a person's would); scripted: `simulated`
NO_PAUSES = ["pilot.outcome_s=0", "pilot.countdown_s=0"]  # the keyboard window's outcome and countdown screens, skipped
REAL_TIME = ["pilot=keyboard", "source=simulated", "episodes=1", "training_episodes=1", "env.max_steps=10", *NO_PAUSES]
FAST = [
    "pilot=laggy", "episodes=2", "training_episodes=1", "break_s=0", "confirm_start=false",
    "progress=false", "env.max_steps=150", "tlx.pairwise=false",
]


class LinearCopilot:
    """A stand-in for the trained copilot: Q-values from a seeded random linear map of its 7-value view."""

    view = "paper"
    name = "random-linear"

    def __init__(self, seed: int = 0):
        rng = np.random.default_rng(seed)
        self.weights = rng.normal(size=(7, 6)).astype(np.float32)
        self.bias = rng.normal(size=6).astype(np.float32)

    def q_values(self, observation):
        return np.asarray(observation, dtype=np.float32) @ self.weights + self.bias

    def q_values_batch(self, observations):
        return self.q_values(observations)


def paper_config(*overrides: str):
    """conf/study.yaml as shipped (the paper's protocol), with `overrides`."""
    with initialize_config_module("blendbench.conf", version_base="1.3"):
        return compose("study", list(overrides))


def study_config(*overrides: str):
    """conf/study.yaml made fast (`FAST`), then `overrides`."""
    return paper_config(*FAST, *overrides)


def answers(rating: float = 50, pick: str = "1"):
    """An `ask` that rates every TLX subscale `rating`, answers `pick` to every pairwise question, Enter otherwise."""

    def ask(prompt: str) -> str:
        if "Which contributed more" in prompt:
            return pick
        if "(0 " in prompt:
            return str(rating)
        return ""

    return ask


@contextlib.contextmanager
def simulator(rate: float):
    """`blendbench-physio-sim` in a process of its own (as a sensor's app would be), under a name of its own.

    Streams are visible machine-wide: a name of its own keeps a test off anyone else's.
    """
    name = f"blendbench-test-{uuid.uuid4().hex[:8]}"
    sim = subprocess.Popen([str(BIN / "blendbench-physio-sim"), "--name", name, "--rate", str(rate), "--seconds", "120"],
                           stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        assert "publishing" in sim.stdout.readline()
        yield name
    finally:
        sim.terminate()
        sim.wait(timeout=10)
