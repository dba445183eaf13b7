"""docs/adding-an-arbitrator.md, run as written: a package that is not blendbench adds an arbitrator both ways."""

import csv
import tomllib

import pyarrow.parquet as pq
import pytest
from rerun.chunk import RrdReader

from cli_helpers import run_cli
from extending_helpers import code_block, write_package

DOC = "adding-an-arbitrator.md"


@pytest.fixture
def outside_package(tmp_path):
    """The doc's module, installed the way pip leaves a package: the module and a .dist-info with its entry points."""
    site = tmp_path / "site"
    write_package(site, DOC, "my_arbitrators", "class MarginSwitch", "blendbench.arbitrators")
    project = tomllib.loads(code_block(DOC, "toml", "blendbench.arbitrators"))
    assert project["project"]["version"] and project["tool"]["setuptools"]["py-modules"] == ["my_arbitrators"]  # complete: pip builds it
    return site


def board(tmp_path):
    with open(tmp_path / "results" / "lunarlander.csv", newline="") as f:
        return list(csv.DictReader(f))


def test_entry_point_arbitrator_runs_from_the_command_line(tmp_path, outside_package):
    out = run_cli("+arbitrator=margin", "+arbitrator.margin=2.0", "pilot=noisy", "episodes=2", cwd=tmp_path,
                  env_extra={"PYTHONPATH": str(outside_package)})
    assert out.returncode == 0, out.stderr
    [row] = board(tmp_path)
    assert row["arbitrator"] == "margin" and row["params"] == "margin=2"
    assert 0.0 < float(row["copilot_share"]) < 1.0


def test_hydra_target_arbitrator_runs_from_a_config_dir_and_from_the_command_line(tmp_path, outside_package):
    conf = tmp_path / "my_conf" / "arbitrator"
    conf.mkdir(parents=True)
    (conf / "margin.yaml").write_text(code_block(DOC, "yaml", "_target_"))
    env = {"PYTHONPATH": str(outside_package)}
    out = run_cli("--config-dir", str(tmp_path / "my_conf"), "+arbitrator=margin", "pilot=noisy", "episodes=2", cwd=tmp_path, env_extra=env)
    assert out.returncode == 0, out.stderr
    out = run_cli("+arbitrator._target_=my_arbitrators.MarginSwitch", "+arbitrator.margin=5.0", "pilot=noisy", "episodes=2",
                  cwd=tmp_path, env_extra=env)
    assert out.returncode == 0, out.stderr
    assert sorted(r["params"] for r in board(tmp_path)) == ["margin=2", "margin=5"]
    assert {r["arbitrator"] for r in board(tmp_path)} == {"margin"}  # one name, whichever way it was loaded


def test_a_bare_target_is_named_module_class_and_a_given_name_wins(tmp_path, outside_package):
    only_module = tmp_path / "only_module"  # the class, without the entry point that names it
    only_module.mkdir()
    (only_module / "my_arbitrators.py").write_text((outside_package / "my_arbitrators.py").read_text())
    env = {"PYTHONPATH": str(only_module)}
    for extra in ([], ["+arbitrator.name=mine"]):
        out = run_cli("+arbitrator._target_=my_arbitrators.MarginSwitch", "+arbitrator.margin=5.0", *extra, "pilot=noisy",
                      "episodes=1", cwd=tmp_path, env_extra=env)
        assert out.returncode == 0, out.stderr
    assert sorted(r["arbitrator"] for r in board(tmp_path)) == ["mine", "my_arbitrators.MarginSwitch"]


def test_entry_point_arbitrator_builds_in_python(outside_package, monkeypatch):
    import importlib
    import sys

    monkeypatch.syspath_prepend(str(outside_package))
    importlib.invalidate_caches()
    from blendbench.arbitrators import Arbitrator, arbitrator_registry, make_arbitrator

    monkeypatch.setattr(arbitrator_registry, "_classes", dict(arbitrator_registry._classes))  # restored afterwards
    monkeypatch.setattr(arbitrator_registry, "_entry_points_loaded", False)
    arbitrator = make_arbitrator({"name": "margin", "margin": 1.5})
    assert isinstance(arbitrator, Arbitrator) and arbitrator.params() == {"margin": 1.5}
    assert type(arbitrator).__module__ == "my_arbitrators" and "my_arbitrators" in sys.modules


def test_one_class_by_its_entry_point_or_its_target_is_one_condition_in_the_table_csv_records_and_recording(tmp_path, outside_package):
    env = {"PYTHONPATH": str(outside_package)}
    outs = []
    for i, way in enumerate(("+arbitrator=margin", "+arbitrator._target_=my_arbitrators.MarginSwitch")):
        outs.append(run_cli(way, "+arbitrator.margin=2.0", "pilot=noisy", "episodes=2", "logger=rerun", f"logger.path=run{i}.rrd",
                            cwd=tmp_path, env_extra=env))
        assert outs[-1].returncode == 0, outs[-1].stderr
    [row] = board(tmp_path)  # the second run replaced the first one's row: one condition_id
    assert row["arbitrator"] == "margin" and "_target_" not in row["condition"]
    records = pq.read_table(tmp_path / "results" / "lunarlander-episodes").to_pydict()
    assert set(records["condition_id"]) == {row["condition_id"]} and set(records["arbitrator"]) == {"margin"}
    assert outs[0].stdout.splitlines()[4] == outs[1].stdout.splitlines()[4]  # the table's row: its label and its numbers
    paths = [{p for p in RrdReader(str(tmp_path / f"run{i}.rrd")).store().schema().entity_paths() if "margin" in p} for i in (0, 1)]
    assert paths[0] and paths[0] == paths[1]


@pytest.mark.parametrize("way, says", [
    (("+arbitrator=margin", "+arbitrator.margn=2.0"), "arbitrator 'margin' does not take arbitrator.margn: it takes margin"),
    (("+arbitrator._target_=my_arbitrators.MarginSwitch", "+arbitrator.margn=2.0"), "arbitrator 'margin' does not take arbitrator.margn: it takes margin"),
    (("+arbitrator=bl", "+arbitrator.margin=0.5"), "arbitrator 'bl' does not take arbitrator.margin: it takes no parameters"),
])
def test_a_parameter_an_arbitrator_does_not_take_is_one_line_naming_it_and_what_it_takes(tmp_path, outside_package, way, says):
    out = run_cli(*way, "episodes=1", cwd=tmp_path, env_extra={"PYTHONPATH": str(outside_package)})
    assert out.returncode == 2 and out.stderr == f"blendbench: error: {says}\n", out.stderr
    assert not (tmp_path / "results").exists()
