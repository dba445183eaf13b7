"""The study's faults (issue 28): waits that never end, two sessions at once, damaged recordings and study files,
a state file or plan that is not this run's. Each is refused in one line that names the value or the file, before
anything is made, and nothing recorded is lost."""

import json
import os
import random
import select
import shutil
import subprocess
import time

import pytest

from blendbench.cli.preflight import preflight
from blendbench.errors import BlendbenchError
from blendbench.cli.study import check_study
from blendbench.study.physio import read_csv
from blendbench.study.recording import read_dataset
from blendbench.study.session_lock import hold
from blendbench.study.state import plan_difference
from blendbench.study.study_data import load_study
from cli_helpers import BIN, run_cli
from test_study_mistakes import assert_one_line, study

ONE_TRIAL = "trials=[{name: BL1, arbitrator: {name: bl}}]"
RUN = ["run", "pilot=laggy", "break_s=0", "confirm_start=false", "episodes=2", "env.max_steps=30",
       "progress=false", "dir=study"]


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    """A study folder with one participant who flew one trial (BL1, 2 episodes, the TLX by the answer model)."""
    root = tmp_path_factory.mktemp("recorded")
    out = study(*RUN, "participant=S01", ONE_TRIAL, cwd=root)
    assert out.returncode == 0, out.stderr
    return root / "study"


@pytest.fixture
def copied(recorded, tmp_path):
    """A copy of the recorded study folder to damage, in `tmp_path/study`."""
    shutil.copytree(recorded, tmp_path / "study")
    return tmp_path / "study"


# Item 5: a break or a stream timeout that would wait forever

def test_an_endless_break_or_stream_timeout_is_refused_before_anything_is_made(tmp_path):
    assert_one_line(study(*RUN, "participant=S01", "break_s=inf", cwd=tmp_path),
                    "break_s=inf is not allowed: break_s must be a finite number of seconds >= 0")
    named = study(*RUN, "participant=S01", "physio.resolve_timeout_s=-1", "physio.streams=[{name: blendbench-physio-sim}]", cwd=tmp_path)
    assert_one_line(named, "physio.resolve_timeout_s=-1 is not allowed: physio.resolve_timeout_s must be a finite number of seconds > 0")
    assert list(tmp_path.iterdir()) == []


def test_a_command_line_left_to_hydra_is_checked_inside_the_job(tmp_path):
    out = study("run", "--config-path", "pkg://blendbench.conf", "participant=S01", "break_s=inf", cwd=tmp_path)
    assert_one_line(out, "break_s=inf is not allowed")  # preflight does not follow --config-path: the job checks again


SECONDS = [
    ("break_s=nan", "break_s=nan is not allowed: break_s must be a finite number of seconds >= 0"),
    ("break_s=-0.5", "break_s=-0.5 is not allowed: break_s must be a finite number of seconds >= 0"),
    ("break_s=abc", "break_s=abc is not allowed: break_s must be a number"),
    ("break_s=true", "break_s=true is not allowed: break_s must be a number"),
    ("physio.resolve_timeout_s=0", "physio.resolve_timeout_s=0 is not allowed"),
    ("physio.resolve_timeout_s=inf", "physio.resolve_timeout_s=inf is not allowed"),
    ("physio.resolve_timeout_s=nan", "physio.resolve_timeout_s=nan is not allowed"),
    ("physio.resolve_timeout_s=-inf", "physio.resolve_timeout_s=-inf is not allowed"),
    ("physio.resolve_timeout_s=soon", "physio.resolve_timeout_s=soon is not allowed: physio.resolve_timeout_s must be a number"),
]


@pytest.mark.parametrize("override,message", SECONDS, ids=[o for o, _ in SECONDS])
def test_every_wait_that_is_not_a_finite_number_of_seconds_is_refused(tmp_path, monkeypatch, override, message):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(BlendbenchError, match="^" + message.replace(".", r"\.")):
        preflight("study", ["participant=S01", override], check_study)
    assert list(tmp_path.iterdir()) == []


def test_a_long_finite_break_is_still_allowed(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    [cfg] = preflight("study", ["participant=S01", "break_s=900", "physio.resolve_timeout_s=0.5"], check_study)
    assert cfg.break_s == 900


# Item 7: two sessions of one participant

def read_until(process, text, timeout=120):
    """What `process` wrote to stdout until `text` appeared (it may lack a newline: a prompt)."""
    seen, end = b"", time.monotonic() + timeout
    while text.encode() not in seen:
        assert time.monotonic() < end and process.poll() is None, (seen.decode(), process.stderr.read().decode())
        if select.select([process.stdout], [], [], 1.0)[0]:
            seen += os.read(process.stdout.fileno(), 4096)
    return seen.decode()


def test_a_second_session_of_a_participant_is_refused_while_the_first_runs_and_nothing_is_lost(tmp_path):
    trials = "trials=[{name: training, arbitrator: {name: bl}, practice: true}, {name: BL1, arbitrator: {name: bl}}]"
    args = [*RUN, "participant=S01", trials, "episodes=1"]
    first = subprocess.Popen([str(BIN / "blendbench-study"), *args, "confirm_start=true"], cwd=tmp_path,
                             stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             env={"PATH": str(BIN), "SDL_VIDEODRIVER": "dummy", "OMP_NUM_THREADS": "1", "HOME": str(tmp_path)})
    try:
        read_until(first, "training (trial 1 of 2) (1 episodes): press Enter to start")
        first.stdin.write(b"\n")
        first.stdin.flush()
        read_until(first, "BL1 (trial 2 of 2) (1 episodes): press Enter to start")  # training flown and saved
        assert_one_line(study(*args, cwd=tmp_path), "participant S01 has a session running (another blendbench-study run holds study/S01/.session.lock)")
        first.stdin.close()  # the first session ends at its prompt: input ended
        assert first.wait(timeout=60) == 2
    finally:
        first.kill()
    folder = tmp_path / "study" / "S01"
    assert (folder / "training-v0").is_dir() and len(list((folder / "sessions").iterdir())) == 1
    state = json.loads((folder / "state.json").read_text())
    assert state["completed"] == ["training"] and len(state["sessions"]) == 1
    hold(folder, "S01").release()  # the lock ended with the first process


# Item 8: damaged recordings and study files

def edit_json(path, change):
    data = json.loads(path.read_text())
    change(data)
    path.write_text(json.dumps(data))


def truncate(path):
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 3])


def rewrite_arrow(path, change):
    """The Arrow file at `path` written again with `change(table)`: a readable file of other content."""
    import pyarrow.feather as feather

    feather.write_feather(change(feather.read_table(path)), path)


def narrow_observations(table):
    import pyarrow as pa

    rows = [row[:3] for row in table.column("observations").to_pylist()]
    return table.set_column(table.schema.get_field_index("observations"), "observations", pa.array(rows, pa.list_(pa.float32(), 3)))


DAMAGES = {
    "a truncated arrow file": (lambda d: truncate(d / "0" / "part-0.arrow"), "0/part-0.arrow: truncated or not an Arrow file"),
    "a random arrow file": (lambda d: (d / "0" / "part-0.arrow").write_bytes(random.Random(0).randbytes(5000)),
                            "0/part-0.arrow: truncated or not an Arrow file"),
    "steps without their infos": (lambda d: rewrite_arrow(d / "0" / "part-0.arrow", lambda t: t.drop_columns(["infos"])),
                                  "data/0: its steps lack the infos pilot_action, copilot_action, source, outcome"),
    "observations of 3 values": (lambda d: rewrite_arrow(d / "0" / "part-0.arrow", narrow_observations),
                                 "0/part-0.arrow: its steps do not fit the spaces in metadata.json (cannot reshape"),
    "a missing arrow file": (lambda d: (d / "1" / "part-0.arrow").unlink(), "1/part-0.arrow: missing: episode 1's steps are not there"),
    "garbage metadata": (lambda d: (d / "metadata.json").write_text("{{garbage"), "data/metadata.json is not valid JSON"),
    "metadata of a list": (lambda d: (d / "metadata.json").write_text("[1]"), "data/metadata.json: it holds a JSON list, not an object"),
    "a wrong total_episodes": (lambda d: edit_json(d / "metadata.json", lambda m: m.update(total_episodes=5)),
                               "data/2: missing: metadata.json says total_episodes=5, and 2 episode folders are there"),
    "too small a total_episodes": (lambda d: edit_json(d / "metadata.json", lambda m: m.update(total_episodes=1)),
                                   "data/metadata.json: total_episodes=1, but 2 episode folders are there"),
    "no total_episodes": (lambda d: edit_json(d / "metadata.json", lambda m: m.pop("total_episodes")),
                          "data/metadata.json: total_episodes=None: a trial holds a whole number >= 1 of episodes"),
    "hdf5": (lambda d: edit_json(d / "metadata.json", lambda m: m.update(data_format="hdf5")),
             "data/metadata.json: data_format='hdf5': blendbench recordings are 'arrow'"),
    "a missing episode folder": (lambda d: shutil.rmtree(d / "0"), "data/0: missing: metadata.json says total_episodes=2"),
    "a garbage observation space": (lambda d: edit_json(d / "metadata.json", lambda m: m.update(observation_space="nope")),
                                    "data/metadata.json: its observation_space is not a gymnasium space"),
    "an observation space of another task": (
        lambda d: edit_json(d / "metadata.json", lambda m: m.update(observation_space=json.dumps(
            {"type": "Box", "dtype": "float32", "shape": [3], "low": [0, 0, 0], "high": [1, 1, 1]}))),
        "data/metadata.json: its observation_space has the shape (3,): env lunarlander has (9,)"),
    "a broken action space": (lambda d: edit_json(d / "metadata.json", lambda m: m.update(action_space="{}")),
                              "data/metadata.json: its action_space is not a gymnasium space"),
    "a record that is text": (lambda d: edit_json(d / "metadata.json", lambda m: m.update(blendbench="x")),
                              "data/metadata.json: its 'blendbench' record is not an object"),
    "a trial without its seed": (lambda d: edit_json(d / "metadata.json", lambda m: m["blendbench"]["trial"].pop("seed")),
                                 "data/metadata.json: its trial lacks seed"),
    "an unknown source": (lambda d: edit_json(d / "metadata.json", lambda m: m.update(source="robot")),
                          "data/metadata.json: source='robot': a recording's source is human or simulated"),
    "an episode without its seed": (lambda d: edit_json(d / "1" / "metadata.json", lambda m: m.pop("seed")),
                                    "data/1/metadata.json: it lacks seed"),
    "garbage episode metadata": (lambda d: (d / "0" / "metadata.json").write_text("xx"), "data/0/metadata.json is not valid JSON"),
    "a missing episode metadata": (lambda d: (d / "0" / "metadata.json").unlink(), "data/0/metadata.json not found"),
}


@pytest.mark.parametrize("damage", list(DAMAGES))
def test_a_damaged_recording_is_one_line_naming_the_file_and_what_is_wrong(copied, damage):
    change, message = DAMAGES[damage]
    change(copied / "S01" / "BL1-v0" / "data")
    with pytest.raises(BlendbenchError) as err:
        read_dataset(copied / "S01" / "BL1-v0")
    assert message in str(err.value) and str(copied) in str(err.value) and "\n" not in str(err.value)


def test_analyze_and_clone_refuse_a_truncated_arrow_file_and_write_nothing(copied):
    arrow = copied / "S01" / "BL1-v0" / "data" / "0" / "part-0.arrow"
    truncate(arrow)
    cwd = copied.parent
    assert_one_line(study("analyze", "study", cwd=cwd), f"{arrow.relative_to(cwd)}: truncated or not an Arrow file")
    assert_one_line(study("clone", "study/S01/BL1-v0", "--out", "clone.pt", cwd=cwd), "truncated or not an Arrow file")
    assert not (copied / "analysis").exists() and not (cwd / "clone.pt").exists()


def test_analyze_refuses_a_tlx_file_without_the_six_ratings(copied):
    (copied / "S01" / "BL1-v0" / "tlx.json").write_text('{"ratings": 5}')
    assert_one_line(study("analyze", "study", cwd=copied.parent),
                    "NASA-TLX file study/S01/BL1-v0/tlx.json is not a blendbench TLX: it has no ratings of the six subscales")
    assert not (copied / "analysis").exists()


TLX_FILES = {
    "a list": ("[1, 2]", "it has no ratings of the six subscales"),
    "five of six ratings": ('{"ratings": {"mental": 50, "physical": 50, "temporal": 50, "performance": 50, "effort": 50}}',
                            "it has no ratings of the six subscales"),
    "choices of text": ('{"ratings": {"mental": 1, "physical": 1, "temporal": 1, "performance": 1, "effort": 1, "frustration": 1}, '
                        '"choices": "mental"}', "its choices 'mental' are not allowed"),
}


@pytest.mark.parametrize("kind", list(TLX_FILES))
def test_every_tlx_file_of_the_wrong_shape_is_one_line_naming_it(copied, kind):
    content, message = TLX_FILES[kind]
    (copied / "S01" / "BL1-v0" / "tlx.json").write_text(content)
    with pytest.raises(BlendbenchError, match=f"NASA-TLX file {copied}/S01/BL1-v0/tlx.json is not a blendbench TLX: {message}"):
        load_study(copied, {"HR": "HR"})


def test_the_recorded_pilot_names_a_missing_arrow_file_not_zero_episodes(copied):
    trial = copied / "S01" / "BL1-v0"
    seed = read_dataset(trial)[0]["blendbench"]["trial"]["seed"]
    (trial / "data" / "0" / "part-0.arrow").unlink()
    out = run_cli("pilot=recorded", f"pilot.dataset={trial}", f"seed={seed}", "episodes=1", "leaderboard.write=false",
                  cwd=copied.parent)
    assert out.returncode == 2 and "0/part-0.arrow: missing" in out.stderr and "holds the 0 episodes" not in out.stderr, out.stderr
    assert len(out.stderr.strip().splitlines()) == 1, out.stderr


@pytest.mark.parametrize("content", ["lsl_time,HR\n1.0,abc\n", "", "lsl_time,HR\n1.0\n"])
def test_a_broken_physiology_file_is_one_line_naming_it(tmp_path, content):
    (tmp_path / "HR.csv").write_text(content)
    with pytest.raises(BlendbenchError, match=f"physiology file {tmp_path / 'HR.csv'} is not the CSV blendbench writes"):
        read_csv(tmp_path / "HR.csv")


# Item 13: a state file that is another participant's, a plan that changed

def test_another_participants_state_file_is_refused(copied):
    (copied / "S02").mkdir()
    shutil.copy(copied / "S01" / "state.json", copied / "S02" / "state.json")
    out = study(*RUN, ONE_TRIAL, "participant=S02", cwd=copied.parent)
    assert_one_line(out, "participant state file study/S02/state.json is S01's, not S02's")
    assert [p.name for p in (copied / "S02").iterdir()] == ["state.json"]
    with pytest.raises(BlendbenchError, match="S02/state.json is S01's, not S02's"):
        load_study(copied, {"HR": "HR"})  # the analysis too


def test_a_changed_plan_is_refused_saying_what_differs(copied):
    before = (copied / "S01" / "state.json").read_text()
    seeds = [t["seed"] for t in json.loads(before)["plan"]]
    out = study(*RUN, "participant=S01", ONE_TRIAL, "episodes=3", "seed=1", cwd=copied.parent)
    assert_one_line(out, f"S01 started with another plan (study/S01/state.json): BL1: episodes 2 -> 3, seed {seeds[0]} -> ")
    assert (copied / "S01" / "state.json").read_text() == before
    assert len(list((copied / "S01" / "sessions").iterdir())) == 1  # no session folder for the refused run


def test_a_plan_of_other_trials_names_both_lists():
    bl1, hoai = {"name": "BL1", "episodes": 2}, {"name": "HoAI", "episodes": 2}
    assert plan_difference([bl1, hoai], [bl1]) == "its trials were ['BL1', 'HoAI'], this run's are ['BL1']"
    assert plan_difference([bl1, hoai], [bl1, {**hoai, "arbitrator": {"name": "hoai"}}]) == "HoAI: arbitrator None -> {'name': 'hoai'}"
