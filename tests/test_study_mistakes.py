"""`blendbench-study run` as the user meets it: bad ids and state files in one line, the docs' dry run without typing,
a lost state rebuilt from the recordings or refused, the end of input during the TLX."""

import json
import subprocess

import pytest

from cli_helpers import BIN

DRY_RUN = ["run", "participant=S01", "pilot=laggy", "break_s=0", "confirm_start=false"]  # docs/study.md, as written
SMALL = ["episodes=1", "training_episodes=1", "env.max_steps=60", "progress=false", "dir=study"]


def study(*args, cwd, typed=None):
    """The command, its answers `typed` into a pipe (None: no input at all)."""
    stdin = {"stdin": subprocess.DEVNULL} if typed is None else {"input": typed}
    return subprocess.run([str(BIN / "blendbench-study"), *args], cwd=cwd, capture_output=True, text=True, **stdin,
                          env={"PATH": str(BIN), "SDL_VIDEODRIVER": "dummy", "OMP_NUM_THREADS": "1", "HOME": str(cwd)}, timeout=300)


def assert_one_line(out, message, besides=()):
    """Exit 2 and one error line holding `message`; lines starting with one of `besides` are let be."""
    assert out.returncode == 2, (out.stdout, out.stderr)
    lines = [line for line in out.stderr.strip().splitlines() if not line.startswith(tuple(besides))]
    assert len(lines) == 1 and lines[0].startswith("blendbench-study: error: ") and message in lines[0], out.stderr


BAD_IDS = [
    (["participant=P01", "++participant=../../x"], "participant='../../x' is not allowed"),
    (["participant=" + "P" * 300 + "01"], "(302 characters) is not allowed: an id has at most 32 characters"),
    ([], "which participant? blendbench-study run participant=P01"),
    (["participant=P01", "break_s=-1"], "break_s=-1 is not allowed"),
    (["participant=P01", "seed=abc"], "seed=abc is not allowed"),
]


@pytest.mark.parametrize("args,message", BAD_IDS, ids=[" ".join(a)[:40] for a, _ in BAD_IDS])
def test_a_bad_setting_is_refused_before_hydra_makes_any_folder(tmp_path, args, message):
    assert_one_line(study("run", *args, cwd=tmp_path), message)
    assert list(tmp_path.iterdir()) == []


STATES = {
    "a list": ("[1, 2]", "it holds a JSON list"),
    "a string": ('"hello"', "it holds a JSON str"),
    "no sessions": ('{"participant": "S01", "created": "x", "plan": [], "completed": []}', "'sessions' is missing"),
    "binary": (b"\x89PNG\r\n\x1a\n\xff\xfe", "is binary, not JSON text"),
    "a folder": (None, "is a folder: expected a JSON file"),
}


@pytest.mark.parametrize("kind", list(STATES))
def test_a_state_file_of_the_wrong_shape_is_one_line(tmp_path, kind):
    content, message = STATES[kind]
    state = tmp_path / "study" / "S01" / "state.json"
    state.parent.mkdir(parents=True)
    if content is None:
        state.mkdir()
    elif isinstance(content, bytes):
        state.write_bytes(content)
    else:
        state.write_text(content)
    assert_one_line(study(*DRY_RUN, *SMALL, cwd=tmp_path), message)
    assert sorted(p.name for p in state.parent.iterdir()) == ["state.json"]  # no session folder either


def test_the_docs_dry_run_needs_no_typing_and_a_lost_state_is_rebuilt_or_refused(tmp_path):
    out = study(*DRY_RUN, *SMALL, cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    assert "S01: every trial done" in out.stdout
    prompts = [line for line in out.stdout.splitlines() if line.endswith("(simulated)")]
    assert len(prompts) == 6 * (6 + 15)  # six trials with a TLX: six ratings and 15 comparisons each, one per line
    assert all(line.count("?") == 1 for line in prompts)
    folder = tmp_path / "study" / "S01"
    tlx = json.loads((folder / "BL1-v0" / "tlx.json").read_text())
    assert tlx["answered_by"]["by"] == "model" and isinstance(tlx["answered_by"]["seed"], int)
    report = study("analyze", "study", cwd=tmp_path)
    assert report.returncode == 0, report.stderr
    assert "The NASA-TLX answers of S01 came from blendbench's seeded answer model" in report.stdout

    state = json.loads((folder / "state.json").read_text())
    (folder / "state.json").unlink()
    other = study(*DRY_RUN, *SMALL, "seed=1", cwd=tmp_path)  # other episodes than the recordings hold
    assert_one_line(other, "S01's state.json is missing and the recordings")
    assert not (folder / "state.json").exists()
    again = study(*DRY_RUN, *SMALL, cwd=tmp_path)
    assert again.returncode == 0, again.stderr
    assert "state.json was missing: rebuilt from 8 recording(s)" in again.stdout and "has done every trial" in again.stdout
    rebuilt = json.loads((folder / "state.json").read_text())
    assert rebuilt["plan"] == state["plan"] and rebuilt["completed"] == state["completed"] and "rebuilt" in rebuilt


def test_piped_tlx_answers_keep_one_prompt_a_line_and_the_end_of_input_is_one_line(tmp_path):
    out = study("run", "participant=P01", "pilot=keyboard", "break_s=0", "confirm_start=false", "episodes=1",
                "training_episodes=1", "env.max_steps=10", "progress=false", "tlx.pairwise=false", "pilot.outcome_s=0",
                "pilot.countdown_s=0", cwd=tmp_path, typed="50\n" * 6)  # BL1's six ratings, then input ends during HoAI's
    behind = "warning: the keyboard window fell behind real time"  # a loaded machine's real-time pacing, not the error
    assert_one_line(out, "input ended (Ctrl-D or no terminal) during trial HoAI's questions", besides=[behind])
    prompts = [line for line in out.stdout.splitlines() if "(0 " in line]
    assert len(prompts) == 7 and all(line.count("?") == 1 for line in prompts), out.stdout  # each prompt on its own line
    assert (tmp_path / "study" / "P01" / "BL1-v0" / "tlx.json").is_file()
    assert (tmp_path / "study" / "P01" / "HoAI-v0").is_dir()  # flown and kept; the next run asks only its TLX


