"""keep=eval: the kept weights are the best greedy evaluation's on held-out seeds, not the best training window's."""

import json

import numpy as np
import torch

from blendbench.copilots.ddqn.copilot import Copilot
from blendbench.copilots.ddqn.train import train_copilot
from blendbench.copilots.ddqn.greedy import greedy_returns
from blendbench.networks.network import numpy_layers

from training_helpers import tiny_settings

# long enough for a full 100-episode window (so keep=best has a window's best), evaluated every 500 steps
BUDGET = dict(max_env_steps=6000, num_envs=8, target_mean=None, updates_per_batch=4, eval_interval=500, eval_episodes=4)


def _score(state_dict, settings) -> float:
    returns = greedy_returns(numpy_layers(state_dict), "paper", True, None, None, settings.eval_episodes, settings.eval_seed)
    return float(np.mean(returns))


def test_keep_eval_keeps_the_best_evaluation_not_the_best_window(tmp_path):
    settings = tiny_settings(**BUDGET, keep="eval")
    by_eval = train_copilot(settings, out=tmp_path / "e.pt", command="test keep=eval")
    by_window = train_copilot(settings.replace(keep="best"))
    assert by_eval.returns == by_window.returns  # evaluating draws from no training stream: the same run
    assert by_eval.weights == "best eval"
    meta = json.loads((tmp_path / "e.json").read_text())["evaluation"]
    scores = [score for _, score in meta["scores"]]
    assert len(scores) >= 12 and meta["scores"][-1][0] == by_eval.env_steps  # every 500 steps, and at the end
    assert meta["episodes"] == 4 and meta["interval_env_steps"] == 500
    assert meta["kept_score"] == max(scores) == round(_score(by_eval.state_dict, settings), 2)
    # the window's best is another snapshot, and a worse one by the held-out evaluation
    assert _score(by_window.state_dict, settings) < max(scores)
    assert any(not torch.equal(by_eval.state_dict[k], by_window.state_dict[k]) for k in by_eval.state_dict)
    assert Copilot.load(tmp_path / "e.pt").metadata["weights"] == "best eval"


def test_greedy_evaluation_episodes_are_fixed_by_their_seed():
    layers = numpy_layers(train_copilot(tiny_settings()).state_dict)
    a, b = (greedy_returns(layers, "paper", True, None, None, 3, 123) for _ in range(2))
    assert np.array_equal(a, b) and not np.isnan(a).any()
