"""The keyboard pilot in a real session: the window per trial, injected keys recorded, closing the window stops it."""

import minari
import numpy as np
import pygame
import pytest

from blendbench.errors import BlendbenchError
from blendbench.study.session import run_session
from test_study_support import NO_PAUSES, LinearCopilot, answers, study_config


def test_a_keyboard_session_records_the_keys_and_closing_the_window_stops_it(tmp_path, monkeypatch):
    # a script presses the keys, so the recording must say `simulated`, not `human`
    cfg = study_config("participant=K01", "pilot=keyboard", "source=simulated", "confirm_start=true",
                       "episodes=1", "training_episodes=1", "env.max_steps=12", *NO_PAUSES)

    def experimenter(prompt):
        """Before BL1 the participant presses UP (and holds it); before HoAI they close the window."""
        events = {"BL1": pygame.event.Event(pygame.KEYDOWN, key=pygame.K_UP), "HoAI": pygame.event.Event(pygame.QUIT)}
        for trial, event in events.items():
            if f"{trial} (" in prompt and "press Enter" in prompt:
                pygame.display.init()  # the window of the trial before is closed; the event queue needs video up
                pygame.event.post(event)
        return answers()(prompt)

    with pytest.raises(BlendbenchError, match="stopped during trial HoAI .*closed the window"):
        run_session(cfg, tmp_path, LinearCopilot(), ask=experimenter)
    run_session(cfg, tmp_path, LinearCopilot(), ask=answers())
    monkeypatch.setenv("MINARI_DATASETS_PATH", str(tmp_path))
    bl1 = minari.load_dataset("K01/BL1-v0")
    assert bl1.storage.metadata["source"] == "simulated"
    timing = bl1.storage.metadata["blendbench"]["real_time"]  # the window's frame rate against real time, in the recording
    assert timing["fps"] == 50 and len(timing["real_time_ratio"]) == 1 and timing["behind"] in (0, 1)
    [episode] = bl1.iterate_episodes()
    assert set(episode.infos["pilot_action"][1:]) == {3} and set(episode.actions) == {3}
    [hoai] = minari.load_dataset("K01/HoAI-v0").iterate_episodes()
    assert set(hoai.infos["pilot_action"][1:]) == {0}  # the window reopened with no key held
    assert np.median(np.diff(hoai.infos["wall_time"][1:])) == pytest.approx(1 / 50, abs=0.008)  # real time, 50 FPS
