# @package _global_
# The paper copilot's network (32-64-32-16), env (flat variant), view and criterion (last-100 training mean >= 180),
# trained faster: 5-step Huber targets (torchrl's MultiStep), ε decaying 0.98 per episode, 64 lanes, and fewer,
# larger updates at a higher learning rate. Chosen by the seeded search benchmarks/tune_fast_preset.py
# (its candidate lanes64_upd32_lr3e-3_eps0.98_nstep5, round 5; every run in benchmarks/results/tune_fast_preset.json).
#   blendbench-train preset=fast
preset: fast
loss: smooth_l1          # Huber (SB3's and Reddy's), not the paper's MSE
n_steps: 5               # 5-step returns
eps_decay: 0.98          # per finished episode (the paper's 0.997): ε reaches 0.01 after 228 episodes
num_envs: 64             # landers in lockstep
frames_per_batch: 512    # 8 steps of each lander
updates_per_batch: 32    # 1 update per 16 env steps ...
batch_size: 256          # ... of 256 transitions: 16 sampled transitions per env step (the paper preset: 32)
lr: 0.003                # Adam
pipeline: true           # collecting beside learning, on two cores where two are free (collect_in=auto), else in turn on one,
                         # with the same numbers (blendbench/copilots/ddqn/collection.py)
