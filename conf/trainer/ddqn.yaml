# @package _global_
# blendbench-train's DDQN schema (blendbench/copilots/ddqn/, docs/copilot.md, docs/reddy.md): every DDQN setting, at the
# paper copilot's values (conf/train.yaml picks it; ddqn/settings.py types and checks it). A SAC agent picks
# conf/trainer/sac.yaml instead, so none of these keys reaches SAC.
# Sources: [paper] Singh & Heard 2023, Sec. III-B-1; [zoo] rl-baselines3-zoo hyperparams/dqn.yml, LunarLander;
# [reddy] Reddy et al. 2018's code (reference/reddy-and-peers.md, section 4); [probe] reference/torchrl-ddqn-probe.md;
# [ours] chosen here, no source.
algorithm: ddqn                          # the trainer blendbench-train runs: ddqn (copilots/ddqn/train.py); conf/trainer/sac.yaml's is sac
resume: null                             # a checkpoint written by blendbench-train: continue that run (docs/copilot.md, "Resuming")
preset: paper                            # the preset's name (set by conf/preset/<name>.yaml; recorded in the metadata)
keep: best                               # the weights a run that misses the criterion keeps: best (the best 100-episode mean's) or last;
                                         # eval: (always) the best greedy evaluation's, below (blendbench/copilots/common/keeper.py)
eval_interval: 10000                     # [ours] keep=eval: evaluate every 10k env steps, and once at the end
eval_episodes: 20                        # [ours] keep=eval: greedy episodes per evaluation
eval_seed: 1000000                       # [ours] keep=eval: evaluation episode k is reset with seed 1000000 + k (never a training episode's)
compile: false                           # torch.compile the update (faster updates, but ~5-10 s to compile; less from a warm cache)
pipeline: false                          # collect the next batch in a second (forked) process while this one trains: two cores,
                                         # the acting weights one batch behind (blendbench/copilots/ddqn/collection.py)
collect_in: auto                         # pipeline=true: where its batches are flown: worker (a second process), trainer (this
                                         # one, one core), auto (the worker only where two cores are free at the start); no number moves

# What it flies and with whom.
task: lunarlander  # the task (blendbench/tasks.py): lunarlander or lunarreacher (the target in the sky); DDQN's are the discrete ones
flat: true      # [paper] the training variant: flat ground, distance term -100|y| (false: the real env, random terrain and pad)
pilot: null     # the pilot in the loop (Reddy's copilots: a conf/pilot config), else none
alpha: null     # [reddy] Q-value blending tolerance during training (needs a pilot); > 0: no ε, the pilot's actions explore

# Budget: training stops at the criterion or at whichever cap comes first.
max_env_steps: 1500000   # [ours] cap on env steps; the criterion took 271k (seed 0) here, 246k-304k (seeds 0-2, compile=true)
max_episodes: 5000       # [ours] cap on finished episodes, ~4x the paper's ~1300

# Criterion: the mean return of the last 100 training episodes (as flown: ε-greedy, flat variant); null: none.
target_mean: 180.0       # [paper] "trained until it achieved an average reward of 180 over the last 100 episodes"

# Exploration: ε = max(eps_min, eps_init * eps_decay ** finished_episodes).
eps_init: 1.0            # [paper] ε decays from 1 (implied: "decays exponentially with each episode")
eps_min: 0.01            # [ours] floor; the paper names none; 0.997**1535 = 0.01
eps_decay: 0.997         # [paper] per finished episode
eps_decay_steps: null    # [reddy] instead: linear from eps_init to eps_min over this many env steps

# Double DQN (blendbench/copilots/ddqn/loss.py: torchrl's DQNLoss and HardUpdate, to the bit), Adam.
hidden: [32, 64, 32, 16]     # [paper] hidden layers (ReLU); the output is 6 Q-values; at most 10,000,000 weights in all
loss: l2                     # [paper] MSE; smooth_l1 is Huber (Reddy)
grad_clip: null              # [paper] no gradient clipping; a number clips the gradient norm (Reddy: 10)
gamma: 0.99                  # [zoo, reddy] discount
lr: 0.001                    # [paper] Adam learning rate
batch_size: 128              # [zoo] transitions per gradient update
buffer_size: 50000           # [zoo, reddy] replay buffer capacity (transitions)
learning_starts: 1000        # [reddy] transitions collected before the first update
target_update_interval: 250  # [zoo] copy the online network to the target every 250 updates
num_envs: 8                  # [probe] landers stepped in lockstep: one numpy forward pass (and one pilot call) for all of them
frames_per_batch: 64         # [probe] frames per batch (8 steps of each lander); ε, the criterion and updates run between batches
updates_per_batch: 16        # [probe] gradient updates per batch: 0.25 per env step, SB3's default train_freq=4 (~2.4x faster than 1 per step)
n_steps: 1                   # [paper] one-step TD targets; n > 1: torchrl's MultiStep n-step returns (blendbench/copilots/ddqn/replay.py)
replay: uniform              # [paper] uniform replay; prioritized: torchrl's TensorDictPrioritizedReplayBuffer on the loss's td_error,
                             # where torchrl's C++ extension loads (not against torch 2.13: refused in one line)
priority_alpha: 0.6          # [ours, after Schaul et al.] prioritized replay: priority exponent
priority_beta: 0.4           # [ours, after Schaul et al.] prioritized replay: importance-weight exponent (fixed)
