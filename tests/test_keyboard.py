"""The keyboard pilot, headless (SDL_VIDEODRIVER=dummy), driven by injected pygame key events."""

import time

import numpy as np
import pygame
import pytest

from blendbench.envs.shared_control import SharedLunarLander
from blendbench.errors import BlendbenchError
from blendbench.evaluation.episode import run_episode
from blendbench.pilots import make_pilot
from blendbench.pilots.keyboard import WindowClosed
from test_study_support import LinearCopilot


@pytest.fixture
def flying():
    """A keyboard pilot attached to a short HoAI episode's env; its window closed afterwards."""
    env = SharedLunarLander("hoai", render_mode="rgb_array", max_steps=25)
    pilot = make_pilot("keyboard")
    pilot.attach(env, "test")
    pygame.event.clear()
    env.reset(seed=0)
    yield pilot, env
    pilot.close()
    env.close()


def press(*keys):
    for key in keys:
        pygame.event.post(pygame.event.Event(pygame.KEYDOWN, key=key))


def release(*keys):
    for key in keys:
        pygame.event.post(pygame.event.Event(pygame.KEYUP, key=key))


def test_keys_map_to_the_six_actions(flying):
    pilot, env = flying
    obs = env.state()
    assert pilot.act(obs) == 0  # no key: no input
    steps = [
        (lambda: press(pygame.K_LEFT), 1),
        (lambda: press(pygame.K_UP), 4),
        (lambda: release(pygame.K_LEFT), 3),
        (lambda: press(pygame.K_RIGHT), 5),
        (lambda: release(pygame.K_UP), 2),
        (lambda: press(pygame.K_LEFT), 1),  # both held: the last pressed steers
        (lambda: release(pygame.K_LEFT), 2),
        (lambda: release(pygame.K_RIGHT), 0),
        (lambda: press(pygame.K_a, pygame.K_SPACE), 0),  # other keys do nothing
    ]
    for inject, action in steps:
        inject()
        assert pilot.act(obs) == action


def test_losing_focus_releases_the_keys_and_esc_or_closing_stops(flying):
    pilot, env = flying
    press(pygame.K_UP)
    assert pilot.act(env.state()) == 3
    pygame.event.post(pygame.event.Event(pygame.WINDOWFOCUSLOST))
    assert pilot.act(env.state()) == 0
    for event in (pygame.event.Event(pygame.KEYDOWN, key=pygame.K_ESCAPE), pygame.event.Event(pygame.QUIT)):
        pygame.event.post(event)
        with pytest.raises(WindowClosed):
            pilot.act(env.state())


def test_the_window_shows_the_lander_as_gymnasium_draws_it(flying):
    pilot, env = flying
    pilot.act(env.state())
    shown = pygame.surfarray.array3d(pygame.display.get_surface()).swapaxes(0, 1)
    frame = env.render()
    below_caption = slice(40, None)
    np.testing.assert_array_equal(shown[below_caption], frame[below_caption])
    assert len(np.unique(frame.reshape(-1, 3), axis=0)) > 3  # sky, ground, lander, flags


def test_an_episode_runs_in_real_time_and_timed_key_events_drive_it(flying):
    pilot, env = flying
    pygame.time.set_timer(pygame.event.Event(pygame.KEYDOWN, key=pygame.K_LEFT), 100, loops=1)
    pygame.time.set_timer(pygame.event.Event(pygame.KEYUP, key=pygame.K_LEFT), 300, loops=1)
    start = time.perf_counter()
    episode = run_episode(env, pilot, LinearCopilot(), seed=1)
    elapsed = time.perf_counter() - start
    assert 0.8 * episode.steps / 50 < elapsed < 2.5 * episode.steps / 50, elapsed  # 50 FPS, with room for a busy machine
    pressed = np.flatnonzero(episode.pilot_actions == 1)
    assert set(episode.pilot_actions) == {0, 1} and np.all(np.diff(pressed) == 1)  # one press, held
    assert 2 <= pressed[0] <= 8 and 5 <= len(pressed) <= 15  # 100 ms in, 200 ms held: ~5 and ~10 frames
    no_input = episode.pilot_actions == 0
    assert np.array_equal(episode.executed_actions[no_input], episode.copilot_actions[no_input])  # HoAI


def test_the_pilot_needs_a_window_on_an_rgb_array_env():
    pilot = make_pilot({"name": "keyboard", "fps": 50})
    with pytest.raises(BlendbenchError, match="no window"):
        pilot.act(np.zeros(9))
    with pytest.raises(BlendbenchError, match="rgb_array"):
        pilot.attach(SharedLunarLander("bl"))
    with pytest.raises(BlendbenchError, match="fps"):
        make_pilot({"name": "keyboard", "fps": 0})


def shown():
    return pygame.surfarray.array3d(pygame.display.get_surface()).swapaxes(0, 1)


def test_the_caption_names_the_condition_and_the_band_lights_the_keys_held(flying):
    pilot, env = flying
    hud_env = SharedLunarLander({"name": "abeta", "beta": 0.3}, render_mode="rgb_array", max_steps=25)
    pilot.attach(hud_env)  # no title: the condition's name, not the arbitrator object's repr
    assert pygame.display.get_caption()[0] == "blendbench: abeta beta=0.3"
    hud_env.reset(seed=0)
    pilot.act(hud_env.state())
    unlit = shown()[:40].copy()
    press(pygame.K_UP)
    pilot.act(hud_env.state())  # draws, then reads the key: the next frame shows it held
    pilot.act(hud_env.state())
    lit = shown()[:40]
    right = slice(pilot.screen.get_width() // 2, None)
    assert (lit[:, right] != unlit[:, right]).any()  # the UP key lights up in the band
    yellow = lambda band: ((band[..., 0] > 200) & (band[..., 1] > 150) & (band[..., 2] < 120)).sum()
    assert yellow(lit[:, right]) > 20 and yellow(unlit[:, right]) == 0
    hud_env.close()


def test_the_outcome_stays_up_then_a_countdown_and_keys_pressed_meanwhile_count(flying):
    pilot, env = flying
    pilot.outcome_s, pilot.countdown_s = 0.3, 0.3
    pilot.hud.outcome_s, pilot.hud.countdown_s = 0.3, 0.3
    run_episode(env, pilot, LinearCopilot(), seed=1)
    before = shown().copy()
    start = time.perf_counter()
    pilot.episode_over("success", True)
    assert time.perf_counter() - start >= 0.3
    after = shown()
    centre = (slice(150, 250), slice(100, 500))
    assert (after[centre] != before[centre]).any()  # the words are on the last frame
    press(pygame.K_LEFT)  # during the countdown
    start = time.perf_counter()
    pilot.reset(seed=2)
    assert time.perf_counter() - start >= 0.3
    env.reset(seed=2)
    assert pilot.act(env.state()) == 1


def test_an_episode_that_falls_behind_real_time_is_warned_about_and_recorded(flying, capsys):
    from blendbench.pilots.keyboard_hud import outcome_text

    pilot, env = flying
    pilot.fps = pilot.real_time.fps = 100_000.0  # 100000 frames a second: no window drawing 600x400 keeps up
    run_episode(env, pilot, LinearCopilot(), seed=1)
    pilot.outcome_s = pilot.hud.outcome_s = 0
    pilot.episode_over("crash", False)
    assert "warning: the keyboard window fell behind real time in episode 1" in capsys.readouterr().err
    timing = pilot.real_time.describe()
    assert timing["behind"] == 1 and timing["real_time_ratio"][0] < 0.9 and pilot.hud.warning.startswith("behind real time")
    assert [outcome_text(*o)[0] for o in [("crash", False), ("success", False), ("success", True), ("timeout", False)]] == [
        "CRASHED", "LANDED", "LANDED ON THE PAD", "TIME UP"]
