"""`blendbench-study clone`: train the `cloned` pilot on recorded pilot observations -> actions.

    blendbench-study clone study/P01/BL1-v0 study/P01/BL2-v0 --out clones/P01.pt

Every step of every episode of the given trials is one example: the pilot's
observation and previous action in, the pilot's action out (the network and
its inputs: `blendbench.pilots.cloned`). Trials the pilot flew alone (BL1, BL2,
training) show the person's own closed-loop behaviour; under Aβ or HoAI the
copilot changed where the lander went. A seeded 10% of the episodes is held
out, and the accuracy on it goes into the model's metadata with the trials it
was trained on. Cross-entropy, Adam (lr 1e-3), minibatches of 256.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from blendbench import __version__
from blendbench.actions import NO_INPUT
from blendbench.errors import BlendbenchError
from blendbench.pilots.cloned import HIDDEN, KIND, clone_features, make_clone_network
from blendbench.study.recording import RecordedEpisode, read_dataset


def episode_examples(rec: RecordedEpisode) -> tuple[np.ndarray, np.ndarray]:
    """(features (T, 15), pilot actions (T,)) of one episode."""
    actions = rec.episode.pilot_actions.astype(np.int64)
    previous = np.concatenate([[NO_INPUT], actions[:-1]])
    return clone_features(rec.episode.states[:-1], previous), actions


def train_clone(trials: Sequence[Path], out: Path, epochs: int = 30, seed: int = 0) -> dict:
    """Train on the trials' episodes, write `out` (.pt) and its .json metadata, and return the metadata."""
    import torch

    from blendbench.networks.checkpoint import save_checkpoint

    if epochs < 1:
        raise BlendbenchError(f"--epochs {epochs} is not allowed: it must be >= 1")
    episodes, sources = [], set()
    for path in trials:
        metadata, recorded = read_dataset(Path(path))
        episodes += recorded
        sources.add(metadata["source"])
    rng = np.random.default_rng(seed)
    held_out = set(rng.choice(len(episodes), size=len(episodes) // 10, replace=False).tolist())
    train = _stack([episodes[i] for i in range(len(episodes)) if i not in held_out])
    test = _stack([episodes[i] for i in held_out]) if held_out else None
    torch.manual_seed(seed)
    network = make_clone_network()
    _fit(network, *train, epochs, rng)
    metadata = {
        "kind": KIND,
        "trials": [str(p) for p in trials],
        "source": "human" if sources == {"human"} else "simulated",
        "examples": int(len(train[1])),
        "held_out_examples": int(len(test[1])) if test else 0,
        "held_out_accuracy": _accuracy(network, *test) if test else None,
        "train_accuracy": _accuracy(network, *train),
        "hidden": list(HIDDEN),
        "epochs": epochs,
        "seed": seed,
        "command": f"blendbench-study clone {' '.join(map(str, trials))} --out {out} --epochs {epochs} --seed {seed}",
        "blendbench_version": __version__,
    }
    save_checkpoint(out, network.state_dict(), metadata)
    return metadata


def _stack(episodes: Sequence[RecordedEpisode]) -> tuple[np.ndarray, np.ndarray]:
    if not episodes:
        raise BlendbenchError("the trials hold no episodes to clone")
    pairs = [episode_examples(rec) for rec in episodes]
    return np.vstack([x for x, _ in pairs]), np.concatenate([y for _, y in pairs])


def _fit(network, x: np.ndarray, y: np.ndarray, epochs: int, rng: np.random.Generator, batch: int = 256) -> None:
    import torch

    x_t, y_t = torch.from_numpy(x), torch.from_numpy(y)
    optimizer = torch.optim.Adam(network.parameters(), lr=1e-3)
    loss_fn = torch.nn.CrossEntropyLoss()
    threads = torch.get_num_threads()
    torch.set_num_threads(1)  # a network this small: 240 steps took 0.24 s on one thread, 9 s on two (2 busy cores)
    try:
        for _ in range(epochs):
            order = torch.from_numpy(rng.permutation(len(y)))
            for start in range(0, len(y), batch):
                index = order[start : start + batch]
                optimizer.zero_grad()
                loss_fn(network(x_t[index]), y_t[index]).backward()
                optimizer.step()
    finally:
        torch.set_num_threads(threads)


def _accuracy(network, x: np.ndarray, y: np.ndarray) -> float:
    import torch

    with torch.no_grad():
        predicted = network(torch.from_numpy(x)).argmax(dim=1).numpy()
    return float(np.mean(predicted == y))
