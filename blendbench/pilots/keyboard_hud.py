"""What the keyboard window shows the person besides the lander: the condition, the keys, the outcome, a countdown.

- the top band: the caption text (participant, trial or condition, episode),
  the three keys with the ones held lit, and a warning when the last episode
  fell behind real time;
- after each episode: its outcome (crashed, landed, landed on the pad, time up)
  over the last frame, for `outcome_s` seconds;
- before the next episode: a countdown of `countdown_s` seconds.

While a message is up the window keeps reading events, so Esc still stops and
keys pressed during the countdown are held when the episode starts.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence

WHITE, LIT, DIM, WARN = (255, 255, 255), (255, 210, 60), (110, 110, 130), (255, 90, 90)
OUTCOMES = {"crash": ("CRASHED", WARN), "success": ("LANDED", WHITE), "timeout": ("TIME UP", WHITE)}


def outcome_text(outcome: str, on_pad: bool) -> tuple[str, tuple[int, int, int]]:
    """The words and colour for an episode's outcome."""
    if outcome == "success" and on_pad:
        return "LANDED ON THE PAD", LIT
    return OUTCOMES.get(outcome, (outcome.upper(), WHITE))


def condition_label(arbitrator) -> str:
    """An arbitrator as a person reads it: `hoai`, `abeta beta=0.5` (not the object's repr)."""
    params = " ".join(f"{k}={v:g}" if isinstance(v, (int, float)) else f"{k}={v}" for k, v in arbitrator.params().items())
    return f"{arbitrator.name} {params}".strip()


class KeyboardHud:
    """Draws on the pilot's pygame `screen`; `pump()` reads the window's events while a message is up."""

    def __init__(self, screen, pump: Callable[[], None], outcome_s: float = 2.0, countdown_s: float = 3.0):
        import pygame

        self.screen = screen
        self.pump = pump
        self.outcome_s = outcome_s
        self.countdown_s = countdown_s
        self.small = pygame.font.Font(None, 24)
        self.big = pygame.font.Font(None, 64)
        self.warning = ""

    def draw_band(self, title: str, episode: int, held: Sequence[int]) -> None:
        """The top band: title and episode on the left, the keys (held ones lit) on the right."""
        import pygame

        self.screen.blit(self.small.render(f"{title}   episode {episode}", True, WHITE), (10, 10))
        x = self.screen.get_width() - 10
        for key, label in ((pygame.K_RIGHT, "RIGHT"), (pygame.K_LEFT, "LEFT"), (pygame.K_UP, "UP main")):
            text = self.small.render(f"[{label}]", True, LIT if key in held else DIM)
            x -= text.get_width() + 8
            self.screen.blit(text, (x, 10))
        if self.warning:
            self.screen.blit(self.small.render(self.warning, True, WARN), (10, 28))

    def show_outcome(self, outcome: str, on_pad: bool) -> None:
        """The episode's outcome over the last frame, for `outcome_s` seconds."""
        words, colour = outcome_text(outcome, on_pad)
        self._hold(lambda left: (words, colour), self.outcome_s)

    def countdown(self, episode: int) -> None:
        """`next episode in 3 ... 2 ... 1` over the last frame, for `countdown_s` seconds."""
        self._hold(lambda left: (f"episode {episode} in {math.ceil(left)}", WHITE), self.countdown_s)

    def _hold(self, message: Callable[[float], tuple[str, tuple[int, int, int]]], seconds: float) -> None:
        import pygame

        if seconds <= 0:
            return
        backdrop = self.screen.copy()
        end = time.monotonic() + seconds
        while (left := end - time.monotonic()) > 0:
            self.pump()
            words, colour = message(left)
            self.screen.blit(backdrop, (0, 0))
            text = self.big.render(words, True, colour)
            self.screen.blit(text, text.get_rect(center=self.screen.get_rect().center))
            pygame.display.flip()
            time.sleep(min(0.05, left))
