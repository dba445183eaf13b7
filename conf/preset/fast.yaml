# @package _global_
# The paper copilot's network (32-64-32-16), env (flat variant), view and criterion (last-100 training mean >= 180),
# trained faster: 3-step Huber targets (torchrl's MultiStep), ε decaying 0.98 per episode, 32 lanes, and fewer,
# larger updates at a higher learning rate. Chosen by the seeded search benchmarks/tune_fast_preset.py
# (its candidate lanes32_upd8_lr3e-3_eps0.98; every run in benchmarks/results/tune_fast_preset.json).
#   blendbench-train preset=fast
preset: fast
loss: smooth_l1          # Huber (SB3's and Reddy's), not the paper's MSE
n_steps: 3               # 3-step returns
eps_decay: 0.98          # per finished episode (the paper's 0.997): ε reaches 0.01 after 228 episodes
num_envs: 32             # landers in lockstep
frames_per_batch: 256    # 8 steps of each lander
updates_per_batch: 8     # 1 update per 32 env steps ...
batch_size: 256          # ... of 256 transitions: 8 sampled transitions per env step (the paper preset: 32)
lr: 0.003                # Adam
