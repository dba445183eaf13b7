"""Replay: what a batch stores (one-step or n-step frames) and how minibatches are drawn (uniform or prioritized).

The paper preset stores one-step frames and draws a batch's minibatches
uniformly in one draw. The fast preset (conf/preset/fast.yaml) may store
n-step frames, made by torchrl's `MultiStep` (the discounted sum of the next n
rewards, the observation n steps on, `steps_to_next_obs`, which the loss turns
into γ^k, `loss.py`), and draw from a `TensorDictPrioritizedReplayBuffer`
on the TD errors the loss writes into each minibatch.
"""

from __future__ import annotations

from collections.abc import Iterator

import torch
from tensordict import TensorDict
from torchrl.data import LazyTensorStorage, TensorDictPrioritizedReplayBuffer, TensorDictReplayBuffer
from torchrl.data.postprocs import MultiStep

from blendbench.errors import BlendbenchError

REPLAY_KEYS = ("observation", ("next", "observation"), ("next", "reward"), ("next", "done"), ("next", "terminated"))


def make_buffer(settings) -> TensorDictReplayBuffer:
    """The replay buffer of `settings.replay`, `buffer_size` frames on a LazyTensorStorage."""
    storage = LazyTensorStorage(settings.buffer_size)
    if settings.replay == "prioritized":
        try:
            return TensorDictPrioritizedReplayBuffer(
                alpha=settings.priority_alpha, beta=settings.priority_beta, storage=storage, priority_key="td_error"
            )
        except RuntimeError:  # its sum trees are torchrl's C++ extension, which must match the installed torch
            raise BlendbenchError(
                f"replay=prioritized is not available with this torchrl install: its sum trees are torchrl's C++ extension, "
                f"which does not load against torch {torch.__version__}; use replay=uniform"
            ) from None
    return TensorDictReplayBuffer(storage=storage)


def replay_frames(batch: TensorDict, gamma: float, n_steps: int) -> TensorDict:
    """The frames the loss reads, flattened time-major (all lanes' first step, then their second, ...).

    Their `action` is the executed one (the env's arbitrator's), not the agent's
    proposal. With `n_steps` > 1 each frame looks n steps ahead within its
    episode and its batch (a frame near the batch's end looks fewer steps ahead,
    `steps_to_next_obs` says how many).
    """
    frames = batch.select(*REPLAY_KEYS)
    frames["action"] = batch["next", "executed_action"]
    if n_steps > 1:
        frames = _n_step(frames, gamma, n_steps)
    return frames.transpose(0, 1).reshape(-1)


def _n_step(frames: TensorDict, gamma: float, n_steps: int) -> TensorDict:
    """torchrl's MultiStep on (lanes, steps) frames, with the end flags of the step it looks ahead to.

    MultiStep moves the `next` observation but leaves `done` and `terminated`
    those of the first step; a frame whose episode ends within its n steps must
    not bootstrap from that final observation, so the flags are gathered too.
    """
    ahead = MultiStep(gamma=gamma, n_steps=n_steps)(frames)
    lanes, steps = frames.batch_size
    last = torch.arange(steps).expand(lanes, steps) + ahead["steps_to_next_obs"].reshape(lanes, steps) - 1  # where `next` now is
    for key in ("done", "terminated"):
        ahead["next", key] = frames["next", key].squeeze(-1).gather(-1, last).unsqueeze(-1)
    return ahead.select(*REPLAY_KEYS, "action", "steps_to_next_obs")


def minibatches(buffer: TensorDictReplayBuffer, settings) -> Iterator[TensorDict]:
    """The `updates_per_batch` minibatches of one batch's updates.

    Uniform: one draw of all of them, with replacement, as separate draws would
    be, ~4x cheaper. Prioritized: one draw per update, and once the caller has
    updated on a minibatch (the loss wrote its `td_error`), its priorities.
    """
    if settings.replay == "uniform":
        yield from buffer.sample(settings.updates_per_batch * settings.batch_size).split(settings.batch_size)
        return
    for _ in range(settings.updates_per_batch):
        minibatch = buffer.sample(settings.batch_size)
        yield minibatch
        buffer.update_tensordict_priority(minibatch)
