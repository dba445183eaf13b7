"""Double DQN training of the paper's copilot, with torchrl (docs/copilot.md).

One loop, read top to bottom, CleanRL-style. The copilot flies the flat
training variant alone, seeing the state without the lander's x, until the
last 100 episodes average `target_mean` (the paper: 180, after about 1300
episodes) or the budget runs out. ε decays per finished episode, as in the paper.

torchrl pieces: `Collector` over a batch of landers, `QValueActor` +
`EGreedyModule`, `TensorDictReplayBuffer` on `LazyTensorStorage`,
`DQNLoss(double_dqn=True)` with `HardUpdate` target copies.
"""

from __future__ import annotations

import copy
import dataclasses
import math
import os
import shlex
import sys
from collections.abc import Mapping
from datetime import datetime, timezone
from pathlib import Path

import gymnasium
import numpy as np
import torch
import torchrl
from omegaconf import DictConfig, OmegaConf
from tensordict.nn import TensorDictSequential
from torchrl.collectors import Collector
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
from torchrl.modules import EGreedyModule, QValueActor
from torchrl.objectives import DQNLoss, HardUpdate
from tqdm import tqdm

import blendbench
from blendbench.copilots.checkpoint import StateDict, save_checkpoint
from blendbench.copilots.network import layer_sizes, make_network
from blendbench.copilots.settings import TrainSettings
from blendbench.copilots.training_env import check_trainable_view, make_training_env
from blendbench.copilots.training_log import WINDOW, TrainingLog
from blendbench.envs.observations import VIEW_SIZES
from blendbench.errors import BlendbenchError

# What DQNLoss reads; storing only these makes sampling and the loss about 1.5x faster (reference/torchrl-ddqn-probe.md).
STORED_KEYS = ("observation", "action", ("next", "observation"), ("next", "reward"), ("next", "done"), ("next", "terminated"))


@dataclasses.dataclass
class TrainResult:
    """What a training run did, and the weights it kept."""

    episodes: int
    env_steps: int
    mean100: float  # the last 100 episodes' mean return when training stopped
    reached_criterion: bool
    returns: list[float]
    wall_s: float
    state_dict: StateDict  # at the criterion; else the best 100-episode mean; else (under 100 episodes) the last
    weights: str  # which of those three `state_dict` is
    weights_mean100: float
    weights_episode: int


def epsilon(settings: TrainSettings, episodes: int) -> float:
    """The paper's ε after `episodes` finished episodes: eps_init * eps_decay**episodes, at least eps_min."""
    return max(settings.eps_min, settings.eps_init * settings.eps_decay**episodes)


def train_copilot(
    settings: TrainSettings | None = None,
    *,
    view: str = "paper",
    name: str = "paper",
    out: str | Path | None = None,
    command: str | None = None,
) -> TrainResult:
    """Train a copilot (settings: conf/train.yaml's by default); with `out`, write its files there.

    `out` is the checkpoint (.pt); its metadata (.json) and training log (.csv)
    go beside it. `command` is recorded in the metadata (default: this
    process's command line). Runs on one CPU thread, the fastest for this
    network (reference/perf-baselines.md).
    """
    settings = settings or TrainSettings.defaults()
    torch.set_num_threads(1)
    torch.manual_seed(settings.seed)  # network init, ε-greedy draws, replay sampling
    np.random.seed(settings.seed)
    env = make_training_env(view, settings.num_envs, settings.seed)

    network = make_network(VIEW_SIZES[view])
    actor = QValueActor(network, in_keys=["observation"], spec=env.action_spec_unbatched)
    explore = EGreedyModule(env.action_spec_unbatched, eps_init=settings.eps_init, eps_end=settings.eps_min)
    loss = DQNLoss(actor, loss_function="l2", delay_value=True, double_dqn=True)
    loss.make_value_estimator(gamma=settings.gamma)
    target_update = HardUpdate(loss, value_network_update_interval=settings.target_update_interval)
    optimizer = torch.optim.Adam(loss.parameters(), lr=settings.lr, fused=True)
    buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(settings.buffer_size), batch_size=settings.batch_size)
    collector = Collector(
        env,
        TensorDictSequential(actor, explore),
        frames_per_batch=settings.frames_per_batch,
        total_frames=-(-settings.max_env_steps // settings.frames_per_batch) * settings.frames_per_batch,  # whole batches
        auto_register_policy_transforms=False,
    )
    learning_starts = max(settings.learning_starts, settings.batch_size)

    log = TrainingLog()
    best_mean100, best = -math.inf, None
    reached = False
    bar = tqdm(total=settings.max_episodes, unit="episode", mininterval=1.0, disable=not settings.progress)
    for batch in collector:
        batch = batch.transpose(0, 1).reshape(-1)  # [envs, T] -> time-major: frames in the order they were stepped
        buffer.extend(batch.select(*STORED_KEYS))
        ended = log.add(batch, epsilon=float(explore.eps))
        bar.set_postfix(mean100=f"{log.mean100:.1f}", eps=f"{float(explore.eps):.3f}", steps=str(log.env_steps), refresh=False)
        bar.update(ended)

        # the weights that flew the latest episodes: keep them if they are the best, stop if they meet the criterion
        if log.full_window and log.mean100 > best_mean100:
            best_mean100, best = log.mean100, (copy.deepcopy(network.state_dict()), log.episodes)
            if best_mean100 >= settings.target_mean:
                reached = True
                break
        if log.episodes >= settings.max_episodes:
            break

        if len(buffer) >= learning_starts:
            for _ in range(settings.updates_per_batch):
                loss_value = loss(buffer.sample())["loss"]
                optimizer.zero_grad()
                loss_value.backward()
                optimizer.step()
                target_update.step()
        explore.eps.fill_(epsilon(settings, log.episodes))
    bar.close()
    collector.shutdown()

    result = _result(log, reached, best, network.state_dict())
    if out is not None:
        _write_files(Path(out), result, log, settings, view, name, command or _this_command())
    return result


def _result(log: TrainingLog, reached: bool, best: tuple | None, last: StateDict) -> TrainResult:
    if best is None:
        state_dict, weights, weights_episode = copy.deepcopy(last), "last", log.episodes
    else:
        state_dict, weights_episode = best
        weights = "criterion" if reached else "best mean100"
    weights_mean100 = float(np.mean(log.returns[max(0, weights_episode - WINDOW) : weights_episode])) if weights_episode else math.nan
    return TrainResult(
        episodes=log.episodes,
        env_steps=log.env_steps,
        mean100=log.mean100,
        reached_criterion=reached,
        returns=log.returns,
        wall_s=log.wall_s,
        state_dict=state_dict,
        weights=weights,
        weights_mean100=weights_mean100,
        weights_episode=weights_episode,
    )


def _write_files(out: Path, result: TrainResult, log: TrainingLog, settings: TrainSettings, view: str, name: str, command: str) -> None:
    """Write the training log (.csv), then the checkpoint (.pt) and, last, its metadata (.json)."""
    log_path = out.with_suffix(".csv")
    log.write_csv(log_path)
    metadata = {
        "name": name,
        "command": command,
        "seed": settings.seed,
        "episodes": result.episodes,
        "env_steps": result.env_steps,
        "final_mean100": _rounded(result.mean100),
        "target_mean100": settings.target_mean,
        "reached_criterion": result.reached_criterion,
        "weights": result.weights,
        "weights_episode": result.weights_episode,
        "weights_mean100": _rounded(result.weights_mean100),
        "wall_s": round(result.wall_s, 1),
        "observation": view,
        "layers": layer_sizes(VIEW_SIZES[view]),
        "versions": {
            "torch": torch.__version__,
            "torchrl": torchrl.__version__,
            "gymnasium": gymnasium.__version__,
            "blendbench": blendbench.__version__,
        },
        "settings": settings.as_dict(),
        "log": log_path.name,
        "created": datetime.now(timezone.utc).isoformat(timespec="seconds"),
    }
    save_checkpoint(out, result.state_dict, metadata)


def _rounded(mean: float) -> float | None:
    """`mean` to 2 decimals for JSON; None (null) for nan, a mean of no episodes."""
    return None if math.isnan(mean) else round(mean, 2)


def _this_command() -> str:
    """This process's command line, with the program's name only (`blendbench-train seed=0`)."""
    return shlex.join([Path(sys.argv[0]).name, *sys.argv[1:]])


def train_from_config(cfg: DictConfig | Mapping) -> TrainResult:
    """Train as conf/train.yaml (composed by Hydra) says and write the files to `cfg.out`."""
    values = OmegaConf.to_container(cfg, resolve=True) if isinstance(cfg, DictConfig) else dict(cfg)
    settings = TrainSettings.from_mapping(values)
    copilot = values.get("copilot") or {}
    view = check_trainable_view(copilot.get("observation", "paper"))
    out = _checked_out(values.get("out"))
    return train_copilot(settings, view=view, name=copilot.get("name", "paper"), out=out)


def _checked_out(out) -> Path:
    """`out` as a path to a .pt file in a writable folder (made if missing), else a one-line error."""
    if not isinstance(out, str) or not out.endswith(".pt"):
        raise BlendbenchError(f"out={out!r} is not allowed: out must be a path ending in .pt")
    path = Path(out)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise BlendbenchError(f"out={out}: cannot create its folder ({err.strerror})") from None
    if not path.parent.is_dir() or not os.access(path.parent, os.W_OK):
        raise BlendbenchError(f"out={out}: its folder {path.parent} is not writable")
    return path
