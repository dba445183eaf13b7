"""pipeline=true (ddqn/collection.py): the Collector in a forked worker, a batch ahead of the learner; seeded, exact, stoppable."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import torch

from blendbench.copilots.ddqn.collection import WORKER_CORES, InlineCollection, LaggedCollection, PipelinedCollection, free_cores
from blendbench.copilots.ddqn.train import _make_collector, train_copilot
from blendbench.copilots.ddqn.policy import LanePolicy
from blendbench.copilots.ddqn.settings import TrainSettings
from blendbench.copilots.ddqn.lanes import TrainingLanes
from blendbench.errors import BlendbenchError
from blendbench.networks.network import make_network, numpy_layers

from training_helpers import forked_children, running, tiny_settings


def _collection(kind, network, settings, seed=0):
    policy = LanePolicy(numpy_layers(network.state_dict()), None, np.random.default_rng([seed, 1]))
    lanes = TrainingLanes("paper", settings.num_envs, seed, flat=True)
    return kind(_make_collector(lanes, policy, settings), policy, network, settings.gamma, settings.n_steps)


def _network(seed):
    torch.manual_seed(seed)
    return make_network(7, [32, 64, 32, 16])


def test_a_batch_is_flown_with_the_weights_and_epsilon_of_its_request_whatever_the_learner_does_meanwhile():
    settings = tiny_settings(n_steps=3)
    inline = _collection(InlineCollection, _network(0), settings)
    inline.request(0.3)
    expected = inline.receive()
    inline.close()

    network = _network(0)
    before = {key: value.clone() for key, value in network.state_dict().items()}
    pipelined = _collection(PipelinedCollection, network, settings)
    pipelined.request(0.3)
    with torch.no_grad():  # the learner moves on while the worker flies
        for parameter in network.parameters():
            parameter.add_(1.0)
    batch = pipelined.receive()
    pipelined.close()
    assert batch.epsilon == expected.epsilon == 0.3
    assert all(torch.equal(batch.flown_by[key], before[key]) for key in before)
    assert (batch.frames == expected.frames).all() and np.array_equal(batch.done, expected.done)
    assert np.array_equal(batch.returns, expected.returns) and not pipelined.worker.is_alive()


def test_without_updates_a_pipelined_run_flies_the_inline_runs_episodes():
    settings = tiny_settings(updates_per_batch=0, max_env_steps=1500, eps_decay=0.9)
    inline, pipelined = train_copilot(settings), train_copilot(settings.replace(pipeline=True))
    assert inline.episodes > 5 and pipelined.returns == inline.returns and pipelined.env_steps == inline.env_steps


def test_a_pipelined_run_is_fixed_by_its_seed_and_is_not_the_inline_run():
    settings = tiny_settings(pipeline=True, max_env_steps=800, learning_starts=32)
    first, second = train_copilot(settings), train_copilot(settings)
    inline = train_copilot(settings.replace(pipeline=False))
    assert first.returns == second.returns
    assert all(torch.equal(first.state_dict[key], second.state_dict[key]) for key in first.state_dict)
    assert not all(torch.equal(first.state_dict[key], inline.state_dict[key]) for key in first.state_dict)  # the weights lag


def test_a_failure_in_the_worker_is_one_line_in_the_trainer():
    settings = tiny_settings()
    pipelined = _collection(PipelinedCollection, _network(0), settings)
    pipelined.network = make_network(7, [8])  # its weights do not fit the worker's policy
    pipelined.request(1.0)
    with pytest.raises(BlendbenchError, match="collecting a training batch failed in the worker process: ValueError: ") as err:
        pipelined.receive()
    pipelined.close()
    assert "\n" not in str(err.value)


def _flown(kind):
    """Three batches of `kind`, the learner changing the weights between a request and its receipt."""
    network, settings = _network(0), tiny_settings(n_steps=3)
    collection, batches = _collection(kind, network, settings), []
    collection.request(0.9)
    for epsilon in (0.5, 0.2, None):
        with torch.no_grad():
            for parameter in network.parameters():
                parameter.mul_(1.1)
        batches.append(collection.receive())
        if epsilon is not None:
            collection.request(epsilon)
    collection.close()
    return batches


def test_the_pipelined_batches_flown_in_this_process_are_the_workers_to_the_bit():
    for here, there in zip(_flown(LaggedCollection), _flown(PipelinedCollection)):
        assert here.epsilon == there.epsilon and (here.frames == there.frames).all() and np.array_equal(here.returns, there.returns)
        assert all(torch.equal(here.flown_by[key], there.flown_by[key]) for key in here.flown_by)


def test_a_pipelined_training_gives_the_same_weights_wherever_its_batches_are_flown():
    settings = tiny_settings(pipeline=True, max_env_steps=800, learning_starts=32)
    worker, here = (train_copilot(settings.replace(collect_in=where)) for where in ("worker", "trainer"))
    assert worker.returns == here.returns and all(torch.equal(worker.state_dict[k], here.state_dict[k]) for k in worker.state_dict)
    assert "in a worker process (collect_in=worker)" in worker.collected and "in this process (collect_in=trainer)" in here.collected


def test_with_every_core_busy_auto_collects_in_this_process():
    spinners = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in os.sched_getaffinity(0)]
    try:
        time.sleep(0.5)
        assert free_cores() < WORKER_CORES
        collected = train_copilot(tiny_settings(pipeline=True, max_env_steps=200, collect_in="auto")).collected
    finally:
        for spinner in spinners:
            spinner.kill()
            spinner.wait()
    assert collected.startswith("pipelined, in this process (collect_in=auto: ") and "fewer than two cores free" in collected


def test_the_fast_preset_pipelines_and_the_paper_preset_does_not():
    assert TrainSettings.defaults("fast").pipeline and not TrainSettings.defaults("paper").pipeline
    assert TrainSettings.from_mapping({k: v for k, v in TrainSettings.defaults().as_dict().items() if k != "pipeline"}).pipeline is False


TRAIN_UNTIL_STOPPED = """
import signal
signal.signal(signal.SIGINT, signal.default_int_handler)  # as in a terminal, even where this test's runner ignores Ctrl-C
from blendbench.copilots.ddqn.train import train_copilot
from blendbench.copilots.ddqn.settings import TrainSettings
settings = TrainSettings.defaults("fast").replace(target_mean=None, max_env_steps=10**8, progress=False, collect_in="worker")
print(train_copilot(settings, out="c.pt").stopped, flush=True)
"""


@pytest.mark.skipif(not Path("/proc/self/task").exists(), reason="reads the process tree from /proc (Linux)")
def test_ctrl_c_stops_a_pipelined_run_writes_its_files_and_leaves_no_worker(tmp_path):
    run = subprocess.Popen([sys.executable, "-c", TRAIN_UNTIL_STOPPED], cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           text=True, start_new_session=True)  # its own process group, as a terminal's Ctrl-C reaches
    deadline = time.time() + 120
    while not (workers := forked_children(run.pid)) and time.time() < deadline:
        time.sleep(0.1)
    assert workers, "the worker never started"
    time.sleep(2)  # into the batches
    os.killpg(run.pid, signal.SIGINT)
    stdout, stderr = run.communicate(timeout=60)
    assert run.returncode == 0, stderr
    assert stdout.split()[-1] == "interrupted" and (tmp_path / "c.json").exists() and (tmp_path / "c.csv").exists()
    assert not any(running(worker) for worker in workers)
