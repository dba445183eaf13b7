"""Where training's batches come from: torchrl's Collector in this process, or in a second one, a batch ahead (`pipeline`).

Inline (`pipeline=false`, the paper preset): a batch is collected when it is
asked for, with the weights as the updates left them, so collecting and
learning take turns on one core.

Pipelined (`pipeline=true`, the fast preset): the Collector runs in a forked
worker process. Batch k+1 is requested as soon as batch k has arrived, with the
weights as they stand then (trained on the batches up to k-1), and the worker
flies it while this process trains on batch k: collecting and learning
overlap on two cores. The acting weights lag the learner by one batch's updates;
everything else is as inline, and a seed still fixes every number, since each
batch is flown with the weights and ε sent with its request, whatever the
timing. With no updates (`updates_per_batch=0`) both give the same batches.

Where the pipelined batches are flown (`collect_in`): `worker` as above;
`trainer`, the same batches (each flown with its request's weights and ε,
when it is received) in this process, on one core, as fast as inline; `auto`
(the default) takes the worker only where two cores are free at the start
(`free_cores`), since a worker sharing a busy machine's last core is slower
than one core alone. No number depends on it.

Either way a batch arrives as a `Batch`: its end flags and returns for the log,
and its frames for replay (`replay.py`), made where it was collected.
"""

from __future__ import annotations

import ctypes
import dataclasses
import multiprocessing
import os
import signal
import sys
import time

import numpy as np
import torch
from tensordict import TensorDict
from torch import nn
from torchrl.collectors import Collector

from blendbench.copilots.ddqn.policy import LanePolicy
from blendbench.copilots.ddqn.replay import replay_frames
from blendbench.errors import BlendbenchError
from blendbench.networks.checkpoint import StateDict
from blendbench.networks.network import numpy_layers

PR_SET_PDEATHSIG = 1  # linux/prctl.h: the signal a process gets when its parent ends
SEPARATOR = "."  # nested keys flattened for the pipe: ("next", "observation") -> "next.observation"


@dataclasses.dataclass
class Batch:
    """One batch: `done` and `returns` (steps, lanes) in lockstep order, its replay `frames`, and what flew it."""

    done: np.ndarray
    returns: np.ndarray  # at a done step, the finished episode's return
    frames: TensorDict
    epsilon: float
    flown_by: StateDict  # the weights that flew it (inline: the network's own tensors, which the next updates change)


WORKER_CORES = 1.5  # collect_in=auto: the free cores (`free_cores`) above which the worker is taken: its own and the trainer's
LOAD_WINDOW_S = 0.2  # how long `free_cores` watches the machine


def make_collection(collector: Collector, policy: LanePolicy, network: nn.Module, gamma: float, n_steps: int, pipeline: bool, collect_in: str):
    """The inline or pipelined collection of `collector`'s batches, flown by `policy` with `network`'s weights, and why that one."""
    if not pipeline:
        return InlineCollection(collector, policy, network, gamma, n_steps), "inline (pipeline=false)"
    if collect_in == "auto" and "fork" not in multiprocessing.get_all_start_methods():
        collect_in, why = "trainer", "collect_in=auto: this platform cannot fork a worker"
    elif collect_in == "auto":
        free = free_cores()
        collect_in, why = ("worker", "two cores free") if free >= WORKER_CORES else ("trainer", "fewer than two cores free")
        why = f"collect_in=auto: {free:.1f} of {len(_own_cores())} core(s) free at the start, {why}"
    else:
        why = f"collect_in={collect_in}"
    kind, where = (PipelinedCollection, "in a worker process") if collect_in == "worker" else (LaggedCollection, "in this process")
    return kind(collector, policy, network, gamma, n_steps), f"pipelined, {where} ({why})"


def free_cores(window_s: float = LOAD_WINDOW_S) -> float:
    """The idle share of this process's cores (`_own_cores`) over `window_s`, summed, from /proc/stat; where it cannot be
    read (not Linux), their number."""
    cores = _own_cores()
    try:
        before = _cpu_times(cores)
        time.sleep(window_s)
        after = _cpu_times(cores)
    except (OSError, ValueError):
        return float(len(cores))
    idle = lambda b, a: (a[0] - b[0]) / max(a[1] - b[1], 1)
    return sum(idle(before[c], after[c]) for c in before if c in after)


def _own_cores() -> set[int]:
    """The cores this process may run on (Linux's `sched_getaffinity`; elsewhere, every core)."""
    return os.sched_getaffinity(0) if hasattr(os, "sched_getaffinity") else set(range(os.cpu_count() or 1))


def _cpu_times(cores: set[int]) -> dict[int, tuple[int, int]]:
    """Core -> (idle and iowait ticks, all ticks) of each of `cores`, from /proc/stat's `cpuN` lines."""
    times = {}
    with open("/proc/stat") as stat:
        for line in stat:
            name, *ticks = line.split()
            if name.startswith("cpu") and name[3:].isdigit() and int(name[3:]) in cores:
                values = [int(t) for t in ticks[:8]]  # user nice system idle iowait irq softirq steal (guest is in user)
                times[int(name[3:])] = (values[3] + values[4], sum(values))
    return times


class InlineCollection:
    """The Collector in this process: `request` sets ε, `receive` collects the batch then, with the weights as they are."""

    def __init__(self, collector: Collector, policy: LanePolicy, network: nn.Module, gamma: float, n_steps: int):
        self.collector, self.policy, self.network, self.gamma, self.n_steps = collector, policy, network, gamma, n_steps
        self.batches = iter(collector)  # collects a batch when asked for it

    def request(self, epsilon: float) -> None:
        self.policy.epsilon = epsilon

    def receive(self) -> Batch:
        done, returns, frames = _parts(next(self.batches), self.gamma, self.n_steps)
        return Batch(done, returns, frames, self.policy.epsilon, self.network.state_dict())

    def close(self) -> None:
        self.collector.shutdown()


class LaggedCollection:
    """The pipelined batches in this process (`collect_in=trainer`): `request` keeps ε and a copy of the weights, `receive`
    flies the batch with them then, so each batch is the one the worker would have flown."""

    def __init__(self, collector: Collector, policy: LanePolicy, network: nn.Module, gamma: float, n_steps: int):
        self.collector, self.policy, self.network, self.gamma, self.n_steps = collector, policy, network, gamma, n_steps
        self.batches, self.sent = iter(collector), []  # sent: the (ε, weights) of each request not yet received, oldest first

    def request(self, epsilon: float) -> None:
        self.sent.append((epsilon, {key: value.detach().clone() for key, value in self.network.state_dict().items()}))

    def receive(self) -> Batch:
        epsilon, weights = self.sent.pop(0)
        acting, self.policy.acting, self.policy.epsilon = self.policy.acting, numpy_layers(weights), epsilon
        try:
            done, returns, frames = _parts(next(self.batches), self.gamma, self.n_steps)
        finally:
            self.policy.acting = acting  # the views of the learner's weights, which evaluations read
        return Batch(done, returns, frames, epsilon, weights)

    def close(self) -> None:
        self.collector.shutdown()


class PipelinedCollection:
    """The Collector in a forked worker: `request` sends it ε and a copy of the acting weights, `receive` waits for that batch."""

    def __init__(self, collector: Collector, policy: LanePolicy, network: nn.Module, gamma: float, n_steps: int):
        if "fork" not in multiprocessing.get_all_start_methods():
            raise BlendbenchError("pipeline=true is not available here: it forks its worker, which this platform cannot; use pipeline=false")
        self.network, self.sent = network, []  # the (ε, weights) of each request not yet received, oldest first
        self.connection, worker_end = multiprocessing.Pipe()
        # forked: the worker inherits the built lanes, policy and collector (nothing is pickled, nothing re-imported)
        self.worker = multiprocessing.get_context("fork").Process(
            target=_work, args=(worker_end, self.connection, collector, policy, gamma, n_steps), daemon=True
        )
        self.worker.start()
        worker_end.close()
        collector.shutdown()  # this process's copy is never iterated

    def request(self, epsilon: float) -> None:
        weights = {key: value.detach().clone() for key, value in self.network.state_dict().items()}
        self.sent.append((epsilon, weights))
        self.connection.send((epsilon, _arrays(numpy_layers(weights))))

    def receive(self) -> Batch:
        try:
            message = self.connection.recv()
        except EOFError:
            raise BlendbenchError(f"the collecting worker process ended (exit code {self.worker.exitcode}) before sending its batch") from None
        if isinstance(message, str):  # the worker's error, one line
            raise BlendbenchError(f"collecting a training batch failed in the worker process: {message}")
        done, returns, frames, size = message
        epsilon, weights = self.sent.pop(0)
        return Batch(done, returns, TensorDict(frames, batch_size=[size]).unflatten_keys(SEPARATOR), epsilon, weights)

    def close(self) -> None:
        """Stop the worker; it holds nothing to save (a batch it may be flying is dropped)."""
        self.worker.terminate()
        self.worker.join()
        self.connection.close()


def _work(connection, trainer_end, collector: Collector, policy: LanePolicy, gamma: float, n_steps: int) -> None:
    """The worker: for each request, set ε and the weights (in place: the policy acts on those arrays), fly a batch, send it.

    It ends with the trainer, however the trainer ends: the trainer's `close`, its death (kill -9 included: Linux's
    parent-death signal), or, elsewhere, the pipe's end once the trainer's end is closed (it is closed here: forked, this
    process has a copy).
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the trainer's to handle; it stops this process
    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # not the trainer's handler (forked with it): SIGTERM ends this process
    _die_with_parent()
    trainer_end.close()
    # one thread: GNU OpenMP's thread pool does not survive fork, and a parallel region of more than one thread (MultiStep's
    # convolution, where the trainer's process had used two) would wait forever on threads this process does not have
    torch.set_num_threads(1)
    batches = iter(collector)
    try:
        while True:
            epsilon, weights = connection.recv()
            policy.epsilon = epsilon
            for array, sent in zip(_arrays(policy.acting), weights):
                np.copyto(array, sent)
            done, returns, frames = _parts(next(batches), gamma, n_steps)
            arrays = {key: value.numpy() for key, value in frames.flatten_keys(SEPARATOR).items()}
            connection.send((done, returns, arrays, frames.shape[0]))
    except EOFError:  # the trainer closed its end
        pass
    except Exception as err:  # noqa: BLE001 - reported to the trainer, which raises it
        connection.send(" ".join(f"{type(err).__name__}: {err}".split()))


def _die_with_parent() -> None:
    """Ask Linux to SIGKILL this process when its parent ends (prctl PR_SET_PDEATHSIG); elsewhere, nothing."""
    if not sys.platform.startswith("linux"):
        return
    ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL)
    if os.getppid() != multiprocessing.parent_process().pid:  # the parent ended before the request took effect
        os._exit(1)


def _arrays(layers) -> list[np.ndarray]:
    """The layers' weights and biases, in order, as one list (what a request sends)."""
    return [array for layer in layers for array in layer]


def _parts(batch: TensorDict, gamma: float, n_steps: int) -> tuple[np.ndarray, np.ndarray, TensorDict]:
    """A Collector's (lanes, steps) batch as a `Batch`'s done, returns and frames."""
    done = batch["next", "done"].squeeze(-1).T.numpy()
    returns = batch["next", "episode_return"].squeeze(-1).T.numpy()
    return done, returns, replay_frames(batch, gamma, n_steps)
