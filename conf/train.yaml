# blendbench-train: train the paper's DDQN copilot with torchrl (blendbench/copilots/ddqn.py, docs/copilot.md).
#   blendbench-train                             retrain the shipped copilot: writes blendbench/assets/paper_copilot.{pt,json,csv}
#   blendbench-train seed=1 out=runs/seed1.pt    another seed, somewhere else
# Sources: [paper] Singh & Heard 2023, Sec. III-B-1; [zoo] rl-baselines3-zoo hyperparams/dqn.yml, LunarLander;
# [reddy] Reddy et al. 2018's code (reference/reddy-and-peers.md, section 4); [probe] reference/torchrl-ddqn-probe.md;
# [ours] chosen here, no source.
defaults:
  - copilot: paper    # the copilot's name and observation view (its `checkpoint` is not read by training)
  - _self_

seed: 0                                  # fixes torch (init, ε-greedy, replay sampling), numpy and the env resets
out: blendbench/assets/paper_copilot.pt  # the checkpoint; its .json metadata and .csv log go beside it; relative to where the command runs
progress: true                           # show a progress bar: episodes, running 100-episode mean, ε

# Budget: training stops at the criterion or at whichever cap comes first.
max_env_steps: 1500000   # [ours] cap on env steps; the criterion took 282k (seed 0) and 344k (seed 1) here
max_episodes: 5000       # [ours] cap on finished episodes, ~4x the paper's ~1300

# Criterion: the mean return of the last 100 training episodes (ε-greedy, flat variant).
target_mean: 180.0       # [paper] "trained until it achieved an average reward of 180 over the last 100 episodes"

# Exploration: ε = max(eps_min, eps_init * eps_decay ** finished_episodes).
eps_init: 1.0            # [paper] ε decays from 1 (implied: "decays exponentially with each episode")
eps_min: 0.01            # [ours] floor; the paper names none; 0.997**1535 = 0.01
eps_decay: 0.997         # [paper] per finished episode

# Double DQN (torchrl DQNLoss, MSE loss, Adam).
gamma: 0.99                  # [zoo, reddy] discount
lr: 0.001                    # [paper] Adam learning rate
batch_size: 128              # [zoo] transitions per gradient update
buffer_size: 50000           # [zoo, reddy] replay buffer capacity (transitions)
learning_starts: 1000        # [reddy] transitions collected before the first update
target_update_interval: 250  # [zoo] copy the online network to the target every 250 updates
num_envs: 8                  # [probe] landers stepped together: 8 cut torchrl's collection cost ~3x per frame (~600 -> ~200 µs)
frames_per_batch: 64         # [probe] frames per collector batch (8 steps of each lander)
updates_per_batch: 16        # [probe] gradient updates per batch: 0.25 per env step, SB3's default train_freq=4 (~2.4x faster than 1 per step)
