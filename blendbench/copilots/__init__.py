"""The copilots, one folder per algorithm (as Stable-Baselines3 has them), and their torchrl training.

- `common/`: what both algorithms share: the training lanes' base (a torchrl env over the shared-control core),
  the keeper of greedy evaluations (`keep=eval`), the training log, the run's files and metadata, interrupts,
  the shipped checkpoints' place, and `load_copilot` (the task's kind of copilot from its config).
- `ddqn/`: Double DQN, the discrete copilots (the paper's, Reddy et al.'s, the reacher's) and the trained pilot:
  the numpy `Copilot`, the training loop, its loss, settings, lanes, policy, replay, collection and resume state.
- `sac/`: Soft Actor-Critic, the continuous copilots and IDA's continuous expert: the numpy `ContinuousCopilot`,
  the training loop, its networks, settings and lanes.
"""

from blendbench.copilots.ddqn.copilot import Copilot

__all__ = ["Copilot"]
