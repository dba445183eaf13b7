"""docs/adding-a-pilot.md, run as written: a package that is not blendbench adds a pilot (a module and its config)
and the real `blendbench` command flies it."""

import csv

import numpy as np
import pytest

from cli_helpers import run_cli
from extending_helpers import code_block, write_package

DOC = "adding-a-pilot.md"


@pytest.fixture
def outside_package(tmp_path):
    """The doc's module and its entry point, laid out as pip leaves a package (a .dist-info), and its config folder."""
    site = tmp_path / "site"
    write_package(site, DOC, "my_pilots", "class HesitantPilot", "blendbench.pilots")
    (tmp_path / "my_conf" / "pilot").mkdir(parents=True)
    (tmp_path / "my_conf" / "pilot" / "hesitant.yaml").write_text(code_block(DOC, "yaml", "name: hesitant"))
    return site


def board(tmp_path, task):
    with open(tmp_path / "results" / f"{task}.csv", newline="") as f:
        return list(csv.DictReader(f))


def test_an_outside_pilot_flies_from_the_command_line(tmp_path, outside_package):
    run = lambda *args: run_cli("--config-dir", str(tmp_path / "my_conf"), "pilot=hesitant", *args, cwd=tmp_path,  # noqa: E731
                                env_extra={"PYTHONPATH": str(outside_package)})
    out = run("+arbitrator=bl", "episodes=2")
    assert out.returncode == 0, out.stderr
    [row] = board(tmp_path, "lunarlander")
    assert (row["pilot"], row["arbitrator"]) == ("hesitant", "bl") and float(row["copilot_share"]) == 0.0
    out = run("pilot.delay=1000", "+arbitrator=hoai", "episodes=2")  # no input all episode long: hoai is the copilot alone
    assert out.returncode == 0, out.stderr
    hoai = next(r for r in board(tmp_path, "lunarlander") if r["arbitrator"] == "hoai")
    assert float(hoai["copilot_share"]) == 1.0 and "pilot.delay=1000" in hoai["condition"]
    out = run("env=lunarreacher", "+arbitrator=abeta", "episodes=2")  # EVERY_TASK: another task too
    assert out.returncode == 0, out.stderr
    assert [r["pilot"] for r in board(tmp_path, "lunarreacher")] == ["hesitant"]
    out = run("pilot.delay=-1", "+arbitrator=bl", "episodes=1")
    assert out.returncode == 2 and "pilot.delay=-1" in out.stderr and len(out.stderr.strip().splitlines()) == 1


def test_the_outside_pilot_waits_then_flies_as_its_base(outside_package, monkeypatch):
    monkeypatch.syspath_prepend(str(outside_package))
    from blendbench.envs.landers import make_lander
    from blendbench.pilots import make_pilot, pilot_registry

    monkeypatch.setattr(pilot_registry, "_classes", dict(pilot_registry._classes))  # restored afterwards
    monkeypatch.setattr(pilot_registry, "_entry_points_loaded", False)
    pilot, optimal = make_pilot({"name": "hesitant", "delay": 3, "base": "optimal"}), make_pilot("optimal")
    pilot.start_episode(0)
    lander = make_lander("lunarlander")
    obs = lander.reset(seed=1)[0]
    actions = [pilot.act(obs) for _ in range(5)]
    assert actions[:3] == [0, 0, 0] and actions[3:] == [optimal.act(obs)] * 2
    assert type(pilot).act_batch([pilot], np.array([obs])).tolist() == [optimal.act(obs)]
