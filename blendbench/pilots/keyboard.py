"""The `keyboard` pilot: a person flying with the arrow keys, in a pygame window that shows the lander in real time.

UP fires the main engine, LEFT / RIGHT steer (the left / right orientation
engine), and keys combine (UP + LEFT is action 4 = 3*1 + 1). No key held is
action 0, "no input" (which HoAI hands to the copilot). With LEFT and RIGHT
both held, the one pressed last counts. Esc or closing the window stops the
session. On a continuous task the keys give a command `[main, lateral]`: UP is
main +1 (full power), else 0 (off); LEFT is lateral -1, RIGHT +1; no key held is
(0, 0), "no input" (inside `hoai`'s dead band).

The window shows an env, so the pilot needs it: `attach(env)`, with an env made
with `render_mode="rgb_array"` (`blendbench-study run` does this). Each `act()`
draws the current state with gymnasium's own renderer, waits for the next frame
time at `fps` (the env's 50 FPS: real time, one step per frame), then reads the
keyboard events that arrived and returns the action of the keys held. Key state
comes only from the KEYDOWN / KEYUP events the pilot processes, so posted events
(`pygame.event.post`, `pygame.time.set_timer`) drive it exactly as a keyboard
does. Keys count as released when the window loses focus.

What the window shows besides the lander (the keys, each episode's outcome, a
countdown to the next) is `keyboard_hud.py`; whether it keeps real time,
`real_time.py` (`self.real_time`, which the study writes into each recording).
"""

from __future__ import annotations

import numpy as np

from blendbench.errors import BlendbenchError
from blendbench.pilots.base import EVERY_TASK, Pilot, register_pilot
from blendbench.pilots.keyboard_hud import KeyboardHud, condition_label
from blendbench.pilots.real_time import WARN_BELOW, RealTimeMeter
from blendbench.settings import number_in


class WindowClosed(BlendbenchError):
    """The participant closed the window or pressed Esc."""


def keys_action(held: list[int], continuous: bool = False):
    """The action of the pygame keys `held` (in the order pressed): 3*main + steer, or a `[main, lateral]` command."""
    import pygame

    steer_keys = [k for k in held if k in (pygame.K_LEFT, pygame.K_RIGHT)]
    steer = 0 if not steer_keys else 1 if steer_keys[-1] == pygame.K_LEFT else 2
    main = int(pygame.K_UP in held)
    if continuous:
        return np.array([float(main), (0.0, -1.0, 1.0)[steer]])
    return 3 * main + steer


@register_pilot("keyboard")
class KeyboardPilot(Pilot):
    """A person at the keyboard; `scale` enlarges gymnasium's 600x400 picture."""

    needs_window = True
    tasks = EVERY_TASK
    settings = {"fps": number_in(0.0, open_low=True), "scale": number_in(0.0, open_low=True), "outcome_s": number_in(0.0), "countdown_s": number_in(0.0)}

    def __init__(self, fps: float = 50.0, scale: float = 1.0, outcome_s: float = 2.0, countdown_s: float = 3.0):
        super().__init__()
        self.fps = self.setting("fps", fps)
        self.scale = self.setting("scale", scale)
        self.outcome_s, self.countdown_s = self.setting("outcome_s", outcome_s), self.setting("countdown_s", countdown_s)
        self.real_time = RealTimeMeter(fps)
        self.env = None
        self.held: list[int] = []
        self.episode = 0

    def attach(self, env, title: str | None = None) -> None:
        """Open the window on `env` (made with render_mode="rgb_array"); `title` (default: the condition) heads it."""
        import pygame

        if getattr(env, "render_mode", None) != "rgb_array":
            raise BlendbenchError('the keyboard pilot shows the env it flies: make the env with render_mode="rgb_array"')
        from gymnasium.envs.box2d.lunar_lander import VIEWPORT_H, VIEWPORT_W

        pygame.display.init()
        pygame.font.init()
        self.screen = pygame.display.set_mode((round(VIEWPORT_W * self.scale), round(VIEWPORT_H * self.scale)))
        title = title or condition_label(env.arbitrator)
        pygame.display.set_caption(f"blendbench: {title}")
        self.hud = KeyboardHud(self.screen, self._read_events, self.outcome_s, self.countdown_s)
        self.real_time = RealTimeMeter(self.fps)  # this window's episodes only
        self.clock = pygame.time.Clock()
        self.env, self.title, self.held, self.episode = env, title, [], 0

    def close(self) -> None:
        """Close the window (between trials, so it does not sit there unresponsive)."""
        import pygame

        if self.env is not None:
            self._finish_episode()
            pygame.display.quit()
            self.env = None

    def reset(self, seed=None):
        super().reset(seed)
        self.episode += 1
        if self.env is not None and self.episode > 1:
            self._finish_episode()
            self.hud.countdown(self.episode)

    def episode_over(self, outcome: str, on_pad: bool) -> None:
        """Show the episode's outcome (crash, success, timeout; on the pad) for `outcome_s` seconds."""
        if self.env is not None:
            self._finish_episode()
            self.hud.show_outcome(outcome, on_pad)

    def _finish_episode(self) -> None:
        ratio = self.real_time.finish(self.episode)
        if ratio is not None:
            self.hud.warning = f"behind real time: {ratio:.0%}" if ratio < WARN_BELOW else ""

    def act(self, observation):
        """The action of the keys held once this frame's time has come (`observation` is what the window shows)."""
        if self.env is None:
            raise BlendbenchError("the keyboard pilot has no window: attach(env) first (blendbench-study run does)")
        self._draw()
        self.clock.tick(self.fps)
        self.real_time.frame()
        self._read_events()
        return self.action()

    def action(self):
        """The task's action for the keys held now (`keys_action`)."""
        return keys_action(self.held, self.task.continuous)

    def _read_events(self) -> None:
        import pygame

        for event in pygame.event.get():
            if event.type == pygame.QUIT or (event.type == pygame.KEYDOWN and event.key == pygame.K_ESCAPE):
                raise WindowClosed("the participant closed the window (or pressed Esc)")
            if event.type == pygame.KEYDOWN and event.key in (pygame.K_UP, pygame.K_LEFT, pygame.K_RIGHT):
                self.held = [k for k in self.held if k != event.key] + [event.key]
            elif event.type == pygame.KEYUP:
                self.held = [k for k in self.held if k != event.key]
            elif event.type == pygame.WINDOWFOCUSLOST:
                self.held = []

    def _draw(self) -> None:
        import pygame

        frame = pygame.surfarray.make_surface(self.env.render().swapaxes(0, 1))
        self.screen.blit(pygame.transform.scale(frame, self.screen.get_size()), (0, 0))
        self.hud.draw_band(self.title, self.episode, self.held)
        pygame.display.flip()
