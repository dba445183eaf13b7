"""Who answers the study's questions: the person at the terminal, or, for a simulated participant, a seeded model.

Every question goes through an `ask(prompt) -> answer` function (tlx.py).
`terminal` reads the person's answer and keeps each prompt on its own line
even when the answers come from a pipe. `SimulatedAnswers` answers by itself,
so a dry run with a simulated pilot needs no typing: NASA-TLX ratings drawn
uniformly from the paper form's 21 marks (0, 5, ..., 100), each pairwise
comparison a fair coin, all from one seed. Its `describe()` goes into the
trial's `tlx.json` and so into the analysis report, which says these answers
are a model's, not a person's.
"""

from __future__ import annotations

import sys

import numpy as np

MODEL = "uniform ratings on the 21 marks 0..100, fair-coin pairwise choices"


def terminal(prompt: str) -> str:
    """The person's answer to `prompt`; EOFError when input has ended (Ctrl-D)."""
    answer = input(prompt)
    if not sys.stdin.isatty():
        print()  # piped answers are not echoed: end the prompt's line ourselves
    return answer


class SimulatedAnswers:
    """A simulated participant's answers, reproducible from `seed`; each prompt and answer printed on its own line."""

    def __init__(self, seed: int):
        self.seed = int(seed)
        self.rng = np.random.default_rng(self.seed)

    def __call__(self, prompt: str) -> str:
        if prompt.rstrip().endswith("[1/2]"):
            answer = str(self.rng.integers(1, 3))
        elif "press Enter" in prompt:
            answer = ""
        else:
            answer = str(5 * int(self.rng.integers(0, 21)))
        print(f"{prompt}{answer}   (simulated)")
        return answer

    def describe(self) -> dict:
        """What answered, for the trial's tlx.json."""
        return {"by": "model", "model": MODEL, "seed": self.seed}
