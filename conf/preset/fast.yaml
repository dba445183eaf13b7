# @package _global_
# The paper copilot's network (32-64-32-16), env (flat variant), view and criterion (last-100 mean >= 180),
# trained faster: n-step Huber targets, faster ε decay, fewer and larger updates.
# Values from the seeded search benchmarks/tune_fast_preset.py (benchmarks/results/tune_fast_preset.json).
#   blendbench-train preset=fast
preset: fast
loss: smooth_l1
n_steps: 3
eps_decay: 0.99
num_envs: 16
frames_per_batch: 128
updates_per_batch: 8
batch_size: 256
lr: 0.002
