# @package _global_
# Reddy et al.'s DDQN recipe (reference/reddy-and-peers.md, sections 3-4), shared by the reddy_<pilot> agents.
# Only what differs from conf/train.yaml (the paper copilot's) is set here.
flat: false                  # the real env: random terrain and pad, Equation 2 reward
target_mean: null            # no criterion: train for the budget, keep the best 100-episode mean
hidden: [64, 64]             # [reddy] baselines mlp([64, 64])
loss: smooth_l1              # [reddy] Huber TD loss
grad_clip: 10.0              # [reddy] gradient-norm clip
batch_size: 32               # [reddy]
target_update_interval: 1500 # [reddy] target copy every 1500 steps (= updates, at one update per env step)
updates_per_batch: 64        # [reddy] one update per env step (Reddy ran them at episode ends; here between batches of 64 frames)
eps_init: 1.0                # [reddy] ε-greedy only when alpha is 0 or null: linear 1 -> 0.02
eps_min: 0.02                # [reddy]
eps_decay_steps: 50000       # [reddy] over the first 10% of the 500k steps
max_env_steps: 500000        # [reddy] 500k env steps (about 7 minutes on one core here)
