"""The DDQN copilot: the real torchrl training loop on tiny budgets, checkpoints, Q-values, the shipped copilot."""

import copy
import json
import shutil
import zipfile
from pathlib import Path

import gymnasium
import numpy as np
import pytest
import torch
from omegaconf import OmegaConf

from blendbench.networks.checkpoint import load_checkpoint, metadata_path, save_checkpoint
from blendbench.copilots.ddqn.copilot import SHIPPED, Copilot
from blendbench.copilots.ddqn.loss import DoubleDQNLoss
from blendbench.copilots.ddqn.train import _make_update, epsilon, train_copilot
from blendbench.networks.network import layer_shapes, make_network
from blendbench.networks.pt_reader import _rebuild_tensor, read_state_dict
from blendbench.copilots.ddqn.settings import TrainSettings
from blendbench.envs import LANDER_ID
from blendbench.envs.observations import copilot_views
from blendbench.errors import BlendbenchError
from cli_helpers import run_cli
from test_double_dqn import replay_batch
from training_helpers import csv_rows, tiny_settings

REPO = Path(__file__).resolve().parents[1]
# -- training ------------------------------------------------------------------


def test_training_loop_writes_a_loadable_checkpoint_metadata_and_log(tmp_path):
    out = tmp_path / "run" / "copilot.pt"
    result = train_copilot(tiny_settings(), out=out, command="test")
    assert result.env_steps >= 300 and result.episodes >= 1 and not result.reached_criterion
    assert len(result.returns) == result.episodes and result.mean100 == pytest.approx(np.mean(result.returns))

    copilot = Copilot.load(out)
    meta = copilot.metadata
    assert (meta["command"], meta["seed"], meta["episodes"], meta["env_steps"]) == ("test", 0, result.episodes, result.env_steps)
    assert meta["reached_criterion"] is False and meta["weights"] == "last"
    assert meta["observation"] == "paper" and meta["layers"] == [7, 32, 64, 32, 16, 6]
    assert set(meta["versions"]) == {"torch", "torchrl", "gymnasium", "blendbench"} and meta["wall_s"] > 0
    assert copilot.name == "paper" and copilot.q_values(np.zeros(7)).shape == (6,)

    rows = csv_rows(out.with_suffix(".csv"))
    assert [float(r["return"]) for r in rows] == pytest.approx(result.returns, abs=0.01)
    assert list(rows[0]) == ["episode", "env_steps", "return", "mean100", "epsilon", "wall_s"]
    assert sorted(p.name for p in out.parent.iterdir()) == ["copilot.csv", "copilot.json", "copilot.pt"]  # no temp files left


def test_epsilon_decays_once_per_finished_episode(tmp_path):
    settings = tiny_settings(max_env_steps=1500)
    train_copilot(settings, out=tmp_path / "c.pt")
    rows = csv_rows(tmp_path / "c.csv")
    batch_of = [(int(r["env_steps"]) - 1) // settings.frames_per_batch for r in rows]
    for row, batch in zip(rows, batch_of):
        finished_before = sum(b < batch for b in batch_of)  # ε is set between batches
        assert float(row["epsilon"]) == pytest.approx(epsilon(settings, finished_before), abs=1e-4)
    assert epsilon(settings, 0) == 1.0 and epsilon(settings, 1) == pytest.approx(0.997)
    assert epsilon(settings, 10_000) == settings.eps_min


def test_training_stops_at_the_criterion_or_keeps_the_best_100_episode_mean():
    settings = tiny_settings(max_env_steps=100_000, max_episodes=110, updates_per_batch=1)
    capped = train_copilot(settings)
    assert not capped.reached_criterion and capped.weights == "best mean100" and capped.episodes >= 110
    window = capped.returns[capped.weights_episode - 100 : capped.weights_episode]
    assert capped.weights_episode >= 100 and capped.weights_mean100 == pytest.approx(np.mean(window))
    assert capped.weights_mean100 >= capped.mean100

    reached = train_copilot(settings.replace(target_mean=-1000.0))  # met as soon as 100 episodes have ended
    assert reached.reached_criterion and reached.weights == "criterion" and 100 <= reached.episodes < 110


def test_the_same_seed_trains_the_same_copilot():
    a, b, c = (train_copilot(tiny_settings(seed=s)) for s in (0, 0, 1))
    assert a.returns == b.returns and a.returns != c.returns
    assert all(torch.equal(a.state_dict[k], b.state_dict[k]) for k in a.state_dict)


# -- compile=true (torch.compile of the update: ~5-10 s to compile) ---------------


def test_compiled_training_runs_and_writes_a_loadable_checkpoint(tmp_path, monkeypatch):
    compiled = []
    real_compile = torch.compile
    monkeypatch.setattr(torch, "compile", lambda fn, *a, **k: compiled.append(fn) or real_compile(fn, *a, **k))
    out = tmp_path / "compiled.pt"
    result = train_copilot(tiny_settings(compile=True), out=out, command="test")
    assert len(compiled) == 1, "compile=True did not torch.compile the update"
    assert result.env_steps >= 300 and result.episodes >= 1
    copilot = Copilot.load(out)
    assert copilot.metadata["settings"]["compile"] is True and copilot.metadata["env_steps"] == result.env_steps
    saved, _ = load_checkpoint(out, "paper")
    assert saved.keys() == result.state_dict.keys() and all(np.array_equal(saved[k], v.numpy()) for k, v in result.state_dict.items())
    q = copilot.q_values_batch(np.random.default_rng(0).normal(size=(8, 7)).astype(np.float32))
    assert q.shape == (8, 6) and np.isfinite(q).all()


def test_the_compiled_update_gives_the_eager_gradients():
    # SGD, not Adam: Adam's first steps are about lr * sign(gradient) and would hide a wrong gradient's size.
    # The weights move between updates, and the last ones come after ddqn stops checking dynamo's guards.
    settings = tiny_settings(compile=True, grad_clip=None)
    torch.manual_seed(0)
    network = make_network(7, settings.hidden)
    initial = next(network.parameters()).detach().clone()
    eager_loss, compiled_loss = (DoubleDQNLoss(net, settings.loss, settings.gamma, 250) for net in (network, copy.deepcopy(network)))
    eager = _make_update(eager_loss, torch.optim.SGD(network.parameters(), lr=0.1), settings.replace(compile=False))
    compiled = _make_update(compiled_loss, torch.optim.SGD(compiled_loss.network.parameters(), lr=0.1), settings)
    generator = torch.Generator().manual_seed(1)
    for step in range(6):
        batch = replay_batch(generator)
        eager(batch.clone())
        compiled(batch.clone())
        pairs = list(zip(eager_loss.network.parameters(), compiled_loss.network.parameters()))
        assert len(pairs) == 10 and all(e.grad is not None and c.grad is not None for e, c in pairs), f"update {step}: no gradient"
        assert all(e.grad.abs().max() > 0 for e, _ in pairs[-2:]), f"update {step}: a zero gradient on the output layer"
        for e, c in pairs:
            torch.testing.assert_close(c.grad, e.grad, rtol=1e-4, atol=1e-6, msg=lambda m: f"update {step}: {m}")
            torch.testing.assert_close(c.detach(), e.detach(), rtol=1e-5, atol=1e-6)
    assert not torch.equal(next(compiled_loss.network.parameters()).detach(), initial), "the weights never moved"


def test_blendbench_train_writes_its_files_to_out(tmp_path):
    out = run_cli("max_env_steps=300", "num_envs=2", "learning_starts=64", "out=run/c.pt", cwd=tmp_path, command="blendbench-train")
    assert out.returncode == 0, out.stderr
    meta = json.loads((tmp_path / "run" / "c.json").read_text())
    assert meta["command"].startswith("blendbench-train max_env_steps=300")
    assert meta["settings"]["num_envs"] == 2 and meta["log"] == "c.csv"
    assert Copilot.load(tmp_path / "run" / "c.pt").metadata["env_steps"] >= 300


@pytest.mark.parametrize(
    "override, named",
    [("max_env_steps=-5", "max_env_steps=-5"), ("eps_decay=1.5", "eps_decay=1.5"), ("out=copilot.txt", "out='copilot.txt'")],
)
def test_blendbench_train_refuses_bad_values_in_one_line(tmp_path, override, named):
    out = run_cli(override, cwd=tmp_path, command="blendbench-train")
    assert out.returncode == 2
    [line] = out.stderr.strip().splitlines()
    assert line.startswith("blendbench: error: ") and named in line


def test_settings_check_types_and_ranges():
    with pytest.raises(BlendbenchError, match="batch_size=True"):
        tiny_settings(batch_size=True)
    with pytest.raises(BlendbenchError, match="multiple of num_envs"):
        tiny_settings(frames_per_batch=63)
    with pytest.raises(BlendbenchError, match="unknown training settings"):
        TrainSettings.from_mapping({**TrainSettings.defaults().as_dict(), "lr_decay": 0.5})


# -- the copilot ---------------------------------------------------------------


def test_numpy_q_values_equal_the_torch_network():
    state_dict, _ = load_checkpoint(SHIPPED, "paper")
    network = make_network(7)
    network.load_state_dict({key: torch.from_numpy(weights.copy()) for key, weights in state_dict.items()})
    copilot = Copilot.load()
    obs = np.random.default_rng(0).normal(size=(256, 7)).astype(np.float32)
    with torch.no_grad():  # in float64, as the copilot computes (float32 would differ in the last bits)
        expected = network.double()(torch.from_numpy(obs).double()).numpy()
    assert copilot.q_values_batch(obs).shape == (256, 6)
    np.testing.assert_allclose(copilot.q_values_batch(obs), expected, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(copilot.q_values(obs[3]), expected[3], rtol=1e-12, atol=1e-12)
    assert [copilot.act(o) for o in obs[:20]] == expected[:20].argmax(axis=1).tolist()
    with pytest.raises(BlendbenchError, match=r"expected \(7,\)"):
        copilot.q_values(np.zeros(9))


def test_the_shipped_copilot_lands_alone_in_the_flat_variant():
    copilot = Copilot.load()
    env = gymnasium.make(LANDER_ID, flat=True)
    returns = []
    for seed in range(50):
        obs, _ = env.reset(seed=seed)
        total, done = 0.0, False
        while not done:
            obs, reward, terminated, truncated, _ = env.step(copilot.act(copilot_views("paper", obs[None], [0])[0]))
            total += reward
            done = terminated or truncated
        returns.append(total)
    assert np.mean(returns) >= 150, f"mean {np.mean(returns):.1f} over seeds 0..49"


def test_the_shipped_copilot_says_how_it_was_made():
    meta = Copilot.load().metadata
    assert meta["command"].startswith("blendbench-train") and meta["observation"] == "paper"
    assert meta["layers"] == [7, 32, 64, 32, 16, 6] and meta["episodes"] > 100
    assert SHIPPED.stat().st_size < 50_000 and (SHIPPED.parent / meta["log"]).is_file()


def test_from_config_reads_the_copilot_group():
    copilot = Copilot.from_config(OmegaConf.load(REPO / "conf" / "copilot" / "paper.yaml"))
    cfg = {"name": "paper", "observation": "paper", "checkpoint": None}
    assert (copilot.name, copilot.view) == ("paper", "paper") and copilot.metadata == Copilot.load().metadata
    with pytest.raises(BlendbenchError, match="not allowed"):
        Copilot.from_config({**cfg, "beta": 0.5})
    with pytest.raises(BlendbenchError, match="unknown copilot observation 'goal'"):
        Copilot.from_config({**cfg, "observation": "goal"})


# -- broken checkpoints --------------------------------------------------------


def copy_of_shipped(tmp_path):
    path = tmp_path / "copilot.pt"
    shutil.copy(SHIPPED, path)
    shutil.copy(metadata_path(SHIPPED), metadata_path(path))
    return path


def assert_one_line_naming(error, path):
    message = str(error.value)
    assert str(path) in message and "\n" not in message
    assert error.value.__suppress_context__ or error.value.__cause__ is None  # no chained traceback


def test_a_missing_checkpoint_is_a_one_line_error(tmp_path):
    path = tmp_path / "nowhere.pt"
    with pytest.raises(BlendbenchError, match="not found") as error:
        Copilot.load(path)
    assert_one_line_naming(error, path)


def test_checkpoints_are_read_without_torch_as_torch_reads_them(tmp_path):
    shipped = sorted(p for p in (REPO / "blendbench" / "assets").glob("*.pt") if not p.name.endswith(".state.pt"))
    odd = tmp_path / "odd.pt"  # a view with an offset and strides (a transposed slice), and other dtypes
    torch.save({"t": torch.arange(12.0).reshape(3, 4)[1:, ::2].t(), "b": torch.tensor([True, False]), "i": torch.arange(3)}, odd)
    for path in [*shipped, odd]:
        ours, theirs = read_state_dict(path), torch.load(path, map_location="cpu", weights_only=True)
        assert list(ours) == list(theirs), path
        for key, tensor in theirs.items():
            expected = tensor.numpy()
            assert ours[key].dtype == expected.dtype and ours[key].shape == expected.shape and np.array_equal(ours[key], expected), (path, key)
    assert len(shipped) > 20


def test_the_shapes_a_checkpoint_is_checked_against_are_the_networks():
    for in_features, hidden in [(7, (32, 64, 32, 16)), (15, (64, 64)), (9, (5,))]:
        built = {key: tuple(value.shape) for key, value in make_network(in_features, hidden).state_dict().items()}
        assert layer_shapes(in_features, hidden) == built


def test_a_storage_shorter_than_its_tensor_is_refused_not_read(tmp_path):
    path = tmp_path / "short.pt"
    torch.save({"w": torch.zeros(4)}, path)
    with zipfile.ZipFile(path) as archive:
        entries = {name: archive.read(name) for name in archive.namelist()}
    entries[next(name for name in entries if name.endswith("/data/0"))] = b"\0" * 8  # 2 float32 values where 4 are read
    with zipfile.ZipFile(path, "w") as archive:
        for name, data in entries.items():
            archive.writestr(name, data)
    with pytest.raises(ValueError):
        read_state_dict(path)
    with pytest.raises(ValueError, match="past its storage"):  # a view as_strided would take past the end
        _rebuild_tensor(np.zeros(2, np.float32), 1, (2,), (1,))


@pytest.mark.parametrize("damage", ["random bytes", "truncated"])
def test_a_corrupt_checkpoint_is_a_one_line_error(tmp_path, damage):
    path = copy_of_shipped(tmp_path)
    data = path.read_bytes()
    path.write_bytes(np.random.default_rng(0).bytes(len(data)) if damage == "random bytes" else data[: len(data) // 2])
    with pytest.raises(BlendbenchError, match="unreadable") as error:
        Copilot.load(path)
    assert_one_line_naming(error, path)


def test_a_checkpoint_for_another_view_is_a_one_line_error(tmp_path):
    with pytest.raises(BlendbenchError, match="takes 7 inputs: expected 15 for the 'reddy' observation view") as error:
        Copilot.load(None, view="reddy")
    assert_one_line_naming(error, SHIPPED)
    path = tmp_path / "wide.pt"
    save_checkpoint(path, make_network(15).state_dict(), {"name": "wide"})
    with pytest.raises(BlendbenchError, match="takes 15 inputs: expected 7") as error:
        Copilot.load(path)
    assert_one_line_naming(error, path)


def test_missing_or_corrupt_metadata_is_a_one_line_error(tmp_path):
    path = copy_of_shipped(tmp_path)
    meta = metadata_path(path)
    meta.write_text("{not json")
    with pytest.raises(BlendbenchError, match="unreadable") as error:
        Copilot.load(path)
    assert_one_line_naming(error, meta)
    meta.unlink()
    with pytest.raises(BlendbenchError, match="not found") as error:
        Copilot.load(path)
    assert_one_line_naming(error, meta)
