"""Double DQN training with torchrl (docs/copilot.md, docs/reddy.md).

One loop, read top to bottom, CleanRL-style. It trains every DDQN agent of blendbench:

- the paper's copilot (view `paper`): flies the flat variant alone, ε decaying
  per finished episode, until the last 100 episodes average `target_mean` (180);
- Reddy et al.'s copilots (view `reddy`): a simulated pilot in the loop, the
  executed (arbitrated) action stored in replay, Q-value blending with α as the
  only exploration when α > 0, ε-greedy when α = 0;
- the trained pilot (view `full`): sees the pad, flies the real env alone;
- the reacher's copilot (view `paper`, `task=lunarreacher`): flies the Lunar
  Reacher alone, its targets hidden, and keeps its best greedy evaluation.

Every agent trains on one task with discrete actions (`task`: the lander, by default, or the reacher).

torchrl supplies the parts: its `Collector` runs the landers, stepped in lockstep
as one batched env (`lanes.py`), in this process or, with `pipeline`, in a
forked worker that flies the next batch while this one trains (`collection.py`),
with a policy acting in numpy on views of the network's weights (`policy.py`, `networks/network.py`:
~10 µs against ~70 µs in torch at these sizes); a replay buffer on
`LazyTensorStorage` keeps the frames, one-step or n-step (torchrl's `MultiStep`; `replay.py`); Double DQN's loss and
target copies learn (`loss.py`: torchrl's `DQNLoss(double_dqn=True)` and
`HardUpdate` to the bit, without their TensorDict plumbing). `preset`
(conf/preset/) picks how fast it learns; `keep=eval` picks the kept weights by
greedy evaluation (`greedy.py`, `common/keeper.py`). The SAC agents train in `sac/train.py`.
"""

from __future__ import annotations

import copy
import dataclasses
import json
import math
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import torch
from omegaconf import DictConfig, OmegaConf
from tensordict import TensorDict
from torchrl.collectors import Collector
from tqdm import tqdm

from blendbench.copilots.common.interrupts import Interrupts
from blendbench.copilots.common.keeper import EvalKeeper
from blendbench.copilots.common.metadata import rounded, write_run_files
from blendbench.copilots.common.run_files import check_finite, checked_out, close_bar, exit_if_interrupted, follow_progress, run_out, this_command
from blendbench.copilots.common.summary import training_summary
from blendbench.copilots.common.training_log import WINDOW, TrainingLog
from blendbench.copilots.ddqn.collection import Batch, make_collection
from blendbench.copilots.ddqn.greedy import eval_keeper
from blendbench.copilots.ddqn.lanes import TrainingLanes, check_pilot_in_the_loop
from blendbench.copilots.ddqn.loss import DoubleDQNLoss
from blendbench.copilots.ddqn.policy import LanePolicy
from blendbench.copilots.ddqn.replay import make_buffer, minibatches
from blendbench.copilots.ddqn.settings import TrainSettings
from blendbench.copilots.ddqn.state import STATE_SUFFIX, load_state, restore, save_state
from blendbench.envs.observations import observation_size
from blendbench.errors import BlendbenchError
from blendbench.networks.checkpoint import StateDict
from blendbench.networks.network import layer_sizes, make_network, numpy_layers
from blendbench.tasks import LANDER


WARMUP_CALLS = 3  # compiled calls before dynamo's guards are skipped


@dataclasses.dataclass
class TrainResult:
    """What a training run did, and the weights it kept."""

    episodes: int
    env_steps: int
    mean100: float  # the last 100 episodes' mean return when training stopped
    reached_criterion: bool
    stopped: str  # criterion, max_env_steps, max_episodes or interrupted
    returns: list[float]
    wall_s: float
    state_dict: StateDict  # keep=eval: the best evaluation's; else at the criterion, or the best 100-episode mean (keep=best), or the last
    weights: str  # which of those three `state_dict` is
    weights_mean100: float
    weights_episode: int
    signal: int | None = None  # stopped "interrupted": the signal that stopped it (SIGINT, SIGTERM), if one was caught
    collected: str = ""  # how its batches were collected, and why (collection.py's make_collection)


def epsilon(settings: TrainSettings, episodes: int, env_steps: int = 0) -> float:
    """ε after `episodes` finished episodes and `env_steps` steps.

    The paper's: eps_init * eps_decay**episodes, at least eps_min. With
    `eps_decay_steps` (Reddy's): linear from eps_init to eps_min over that many env steps.
    """
    if settings.eps_decay_steps is not None:
        fraction = min(1.0, env_steps / settings.eps_decay_steps)
        return settings.eps_init + fraction * (settings.eps_min - settings.eps_init)
    return max(settings.eps_min, settings.eps_init * settings.eps_decay**episodes)


def train_copilot(
    settings: TrainSettings | None = None,
    *,
    view: str = "paper",
    name: str = "paper",
    pilot: Mapping | None = None,
    out: str | Path | None = None,
    command: str | None = None,
    resume: str | Path | None = None,
    save_training_state: bool = False,
) -> TrainResult:
    """Train a DDQN agent (settings: conf/trainer/ddqn.yaml's by default); with `out`, write its files there.

    `view` is what it observes (`paper`, `reddy`, `full`); `pilot` the config of
    the pilot in the loop (Reddy's view only). `out` is the checkpoint (.pt); its
    metadata (.json) and training log (.csv) go beside it, and with
    `save_training_state` the state `resume` continues from (.state.pt,
    `state.py`). `command` is recorded in the metadata (default: this
    process's command line). Runs on one CPU thread, the fastest for these
    networks (reference/perf-baselines.md). Ctrl-C or SIGTERM stops it early and
    still writes every file, a second signal included ("stopped": "interrupted",
    `common/interrupts.py`); a loss or weight that stops being finite stops it with a
    one-line error and writes none.
    """
    settings = settings or TrainSettings.defaults()
    check_pilot_in_the_loop(view, pilot, settings.alpha)
    layers = layer_sizes(observation_size(view, settings.task), settings.hidden)
    state = _resumed_state(resume, layers, settings.task) if resume is not None else None
    run_seed = settings.seed + (state["log"]["env_steps"] if state else 0)  # a resumed run draws new streams
    follow_progress(settings.progress)
    torch.set_num_threads(1)
    torch.manual_seed(run_seed)  # network init, replay sampling
    network = make_network(observation_size(view, settings.task), settings.hidden)
    loss = DoubleDQNLoss(network, settings.loss, settings.gamma, settings.target_update_interval)
    optimizer = torch.optim.Adam(network.parameters(), lr=settings.lr, fused=True)
    buffer = make_buffer(settings)
    update = _make_update(loss, optimizer, settings)
    learning_starts = max(settings.learning_starts, settings.batch_size)
    # acting reads views of the weights (they follow every optimizer step); its rng draws the ε-greedy coins
    policy = LanePolicy(numpy_layers(network.state_dict()), settings.alpha, np.random.default_rng([run_seed, 1]))
    lanes = TrainingLanes(view, settings.num_envs, run_seed, settings.flat, pilot, settings.alpha, settings.task)
    collector = _make_collector(lanes, policy, settings)

    log, best = restore(state, loss, optimizer) if state else (TrainingLog(), None)
    best_mean100 = _window_mean(log.returns, best[1]) if best else -math.inf
    evaluations = eval_keeper(settings, view, pilot) if settings.keep == "eval" else None  # a resumed run's start anew
    stopped = None
    bar = tqdm(initial=log.env_steps, total=settings.max_env_steps, unit="step", unit_scale=True, mininterval=1.0, disable=not settings.progress)
    with Interrupts() as interrupts:
        collection, collected = make_collection(collector, policy, network, settings.gamma, settings.n_steps, settings.pipeline, settings.collect_in)
        try:
            collection.request(_exploration(settings, log))
            while stopped is None:
                batch = collection.receive()
                _record_episodes(batch, log)
                buffer.extend(batch.frames)
                bar.set_postfix(episodes=f"{log.episodes}/{settings.max_episodes}", mean100=f"{log.mean100:.1f}", eps=f"{batch.epsilon:.3f}", refresh=False)
                bar.update(log.env_steps - bar.n)

                # the weights that flew the latest episodes: keep them if they are the best, stop if they meet the criterion
                if log.full_window and log.mean100 > best_mean100:
                    best_mean100, best = log.mean100, (copy.deepcopy(batch.flown_by), log.episodes)
                stopped = _stop_reason(settings, log, best_mean100)
                if evaluations and (stopped or evaluations.due(log.env_steps)):
                    evaluations.evaluate(policy.acting, network.state_dict, log.env_steps, log.episodes)

                if stopped is None:
                    collection.request(_exploration(settings, log))  # pipelined: flown while this batch trains
                    if len(buffer) >= learning_starts and settings.updates_per_batch:
                        for minibatch in minibatches(buffer, settings):
                            last_loss = update(minibatch)
                            loss.step_target()
                        check_finite(last_loss, network.parameters(), log.env_steps)
        except KeyboardInterrupt:
            stopped = "interrupted"
        finally:
            interrupts.stop_raising()  # a later signal must not cut the files short
            collection.close()
            close_bar(bar, stopped)

        result = _result(log, stopped, _kept(settings, stopped, best, evaluations), network.state_dict(), settings.keep)
        result.signal = interrupts.signal if stopped == "interrupted" else None
        result.collected = collected
        if out is not None:
            out, earlier = Path(out), state.get("commands", []) if state else []
            _write_files(out, result, log, settings, view, name, pilot, command or this_command(), resume, earlier, evaluations)
            if save_training_state:
                save_state(out, layers, loss, optimizer, log, best, [*earlier, command or this_command()])
    return result


def _resumed_state(resume: str | Path, layers: list[int], task: str) -> dict:
    """The training state `resume` continues, if its run flew `task` (its metadata's; none: the lander), else a one-line error."""
    state = load_state(resume, layers)
    try:
        flown = json.loads(Path(resume).with_suffix(".json").read_text()).get("task", LANDER.name)
    except (OSError, ValueError, AttributeError):
        flown = task  # no readable metadata: the state alone says what it can (its layers)
    if flown != task:
        raise BlendbenchError(f"resume={resume} trained on task {flown}: this run's is task={task} (same task needed)")
    return state


def _kept(settings: TrainSettings, stopped: str, best: tuple | None, evaluations: EvalKeeper | None) -> tuple | None:
    """The (state_dict, episodes) to keep: the best evaluation's (keep=eval), the criterion's or best mean's, or None: the last."""
    if evaluations is not None:
        return evaluations.best
    return None if settings.keep == "last" and stopped != "criterion" else best


def _stop_reason(settings: TrainSettings, log: TrainingLog, best_mean100: float) -> str | None:
    """Why training stops after this batch: the criterion, a cap, or not (None)."""
    if settings.target_mean is not None and best_mean100 >= settings.target_mean:
        return "criterion"
    if log.episodes >= settings.max_episodes:
        return "max_episodes"
    if log.env_steps >= settings.max_env_steps:
        return "max_env_steps"
    return None


def _make_update(loss: DoubleDQNLoss, optimizer: torch.optim.Optimizer, settings: TrainSettings):
    """One gradient step on a sampled batch: the loss and its gradient (compiled with `compile`), optional norm clipping, Adam.

    The update returns the batch's loss (detached).
    """
    parameters = list(loss.network.parameters())

    def backward(batch: TensorDict) -> torch.Tensor:
        value = loss(batch)
        value.backward()
        return value.detach()

    if settings.compile:
        backward = _compiled(backward)

    def update(batch: TensorDict) -> torch.Tensor:
        optimizer.zero_grad()
        value = backward(batch)
        if settings.grad_clip is not None:
            torch.nn.utils.clip_grad_norm_(parameters, settings.grad_clip)
        optimizer.step()
        return value

    return update


def _compiled(backward):
    """`torch.compile(backward)`, skipping dynamo's guard checks once warm (~20% of an update).

    Safe here: every minibatch has the same keys, shapes and dtypes, so no call
    after the first few could need another graph.
    """
    compiled, calls = torch.compile(backward), 0

    def call(batch: TensorDict) -> torch.Tensor:
        nonlocal calls
        with torch.compiler.set_stance(skip_guard_eval_unsafe=calls >= WARMUP_CALLS):
            value = compiled(batch)
        calls += 1
        return value

    return call


def _make_collector(lanes: TrainingLanes, policy: LanePolicy, settings: TrainSettings) -> Collector:
    """torchrl's Collector over the lanes, `frames_per_batch` frames a batch, for as long as it is asked."""
    return Collector(
        lanes,
        policy,
        frames_per_batch=settings.frames_per_batch,
        total_frames=-1,
        trust_policy=True,  # used as it is: no wrapping, no device moves
        track_traj_ids=False,  # episodes are counted from `done` (`_record_episodes`)
        use_buffers=False,  # also spares the policy a trial call at start, which would draw from the ε stream
        auto_register_policy_transforms=False,  # DQN needs no InitTracker
    )


def _exploration(settings: TrainSettings, log: TrainingLog) -> float:
    """The ε of the next batch: none when α > 0 (the pilot's actions explore), else the schedule's after the logged episodes."""
    return 0.0 if settings.alpha else epsilon(settings, log.episodes, log.env_steps)


def _record_episodes(batch: Batch, log: TrainingLog) -> None:
    """Add the batch's steps to the log, one lockstep step at a time."""
    for done_t, returns_t in zip(batch.done, batch.returns):
        log.add(done_t, returns_t[done_t].tolist(), batch.epsilon)


def _window_mean(returns: list[float], episode: int) -> float:
    """The mean return of the 100 episodes up to `episode`; nan for none."""
    return float(np.mean(returns[max(0, episode - WINDOW) : episode])) if episode else math.nan


def _result(log: TrainingLog, stopped: str, best: tuple | None, last: StateDict, keep: str) -> TrainResult:
    reached = stopped == "criterion"
    if best is None:
        state_dict, weights, weights_episode = copy.deepcopy(last), "last", log.episodes
    else:
        state_dict, weights_episode = best
        weights = "best eval" if keep == "eval" else "criterion" if reached else "best mean100"
    return TrainResult(
        episodes=log.episodes,
        env_steps=log.env_steps,
        mean100=log.mean100,
        reached_criterion=reached,
        stopped=stopped,
        returns=log.returns,
        wall_s=log.wall_s,
        state_dict=state_dict,
        weights=weights,
        weights_mean100=_window_mean(log.returns, weights_episode),
        weights_episode=weights_episode,
    )


def _write_files(
    out: Path, result: TrainResult, log: TrainingLog, settings: TrainSettings, view: str, name: str, pilot, command: str, resume, earlier,
    evaluations: EvalKeeper | None = None,
) -> None:
    """Write the run's files (`common/metadata.py`) with DDQN's fields."""
    fields = {
        "name": name,
        "command": command,
        "seed": settings.seed,
        "preset": settings.preset,
        "episodes": result.episodes,
        "env_steps": result.env_steps,
        "final_mean100": rounded(result.mean100),
        "target_mean100": settings.target_mean,
        "reached_criterion": result.reached_criterion,
        "stopped": result.stopped,
        "weights": result.weights,
        "weights_episode": result.weights_episode,
        "weights_mean100": rounded(result.weights_mean100),
        "wall_s": round(result.wall_s, 1),
        "evaluation": None if evaluations is None else evaluations.metadata(),  # keep=eval: the greedy evaluations (common/keeper.py)
        "task": settings.task,  # what it flew (tasks.py); checkpoints written before tasks existed have none: lunarlander
        "observation": view,
        "layers": layer_sizes(observation_size(view, settings.task), settings.hidden),
        "env": {"flat": settings.flat},
        "pilot": pilot,  # the pilot in the loop (Reddy's copilots), else null
        "alpha": settings.alpha,  # the Q-value blending tolerance during training, else null
        "resumed_from": None if resume is None else str(resume),
        "earlier_commands": earlier,  # the commands of the run this one resumed, oldest first
    }
    write_run_files(out, result.state_dict, log, fields, settings.as_dict())


def train_from_config(cfg: DictConfig | Mapping) -> TrainResult:
    """Train a DDQN agent as conf/train.yaml (composed by Hydra, `agent=` choosing the recipe) says; write the files to `cfg.out`.

    A run a signal stopped exits, once its files are written, with 128 + the signal's number (130, 143).
    """
    values = OmegaConf.to_container(cfg, resolve=True) if isinstance(cfg, DictConfig) else dict(cfg)
    settings = TrainSettings.from_mapping(values)
    resume = values.get("resume")
    if resume is not None and not isinstance(resume, str):
        raise BlendbenchError(f"resume={resume!r} is not allowed: resume must be the path of a checkpoint written by blendbench-train")
    out = checked_out(run_out(values.get("out"), values.get("ship", False)), STATE_SUFFIX)
    result = train_copilot(
        settings,
        view=values.get("observation", "paper"),
        name=values.get("name", "paper"),
        pilot=values.get("pilot"),
        out=out,
        resume=resume,
        save_training_state=True,
    )
    exit_if_interrupted(result.stopped, result.signal, out, resumable=True)
    print(training_summary(result, out, (".pt", ".json", ".csv", STATE_SUFFIX), values, result.collected))
    return result
