# blendbench-train: train a DDQN agent with torchrl (blendbench/copilots/ddqn.py, docs/copilot.md, docs/reddy.md).
#   blendbench-train                             retrain the shipped paper copilot: writes blendbench/assets/paper_copilot.{pt,json,csv,state.pt}
#   blendbench-train seed=1                      another training seed: blendbench/assets/paper_seed1_copilot.* (copilot=paper copilot.seed=1)
#   blendbench-train seed=1 out=runs/seed1.pt    another seed, somewhere else
#   blendbench-train agent=trained_pilot         the trained pilot (sees the pad, real env): blendbench/assets/trained_pilot.*
#   blendbench-train agent=reddy_laggy           Reddy's copilot for the laggy pilot (also reddy_noisy, reddy_noop, reddy_sensor)
#   blendbench-train agent=reacher_copilot preset=fast   the discrete Lunar Reacher's goal-blind copilot: blendbench/assets/reacher_copilot.* (docs/copilot.md)
#   blendbench-train preset=fast                the same copilot (network, env, view, criterion), trained faster (conf/preset/fast.yaml, benchmarks/README.md)
#   blendbench-train agent=reddy_noop keep=eval  keep the weights of the best greedy evaluation on held-out seeds (docs/copilot.md)
#   blendbench-train agent=reddy_laggy resume=blendbench/assets/reddy_laggy_copilot.pt max_env_steps=500000   continue a run
#   blendbench-train agent=lander_continuous_copilot    a goal-blind continuous copilot, trained with SAC (also reacher_continuous_copilot)
# The values below are the paper copilot's; an `agent` (conf/agent/) overrides the ones its recipe changes.
# Sources: [paper] Singh & Heard 2023, Sec. III-B-1; [zoo] rl-baselines3-zoo hyperparams/dqn.yml, LunarLander;
# [reddy] Reddy et al. 2018's code (reference/reddy-and-peers.md, section 4); [probe] reference/torchrl-ddqn-probe.md;
# [ours] chosen here, no source.
defaults:
  - copilot: paper    # the copilot's name and observation view (its `checkpoint` is not read by training)
  - _self_
  - agent: paper_copilot   # what to train: paper_copilot, trained_pilot, reddy_laggy, reddy_noisy, reddy_noop, reddy_sensor, reacher_copilot,
                           # lander_continuous_copilot, reacher_continuous_copilot (SAC: blendbench/copilots/sac.py)
  - preset: paper          # how fast it learns: paper (these values, which made the shipped copilots) or fast (conf/preset/)

algorithm: ddqn                          # ddqn (blendbench/copilots/ddqn.py) or sac (continuous copilots, set by their agent: sac.py)
seed: 0                                  # fixes torch (init, replay sampling), numpy (ε-greedy, pilots) and the env resets
name: ${copilot.name}                    # the agent's name (in its metadata)
observation: ${copilot.observation}      # what it sees: paper (7 values), reddy (15, needs a pilot), full (9, the pilot's view)
out: blendbench/assets/${name}${seed_suffix:${seed}}_copilot.pt  # the checkpoint (seed k > 0: <name>_seed<k>_copilot.pt); its .json metadata, .csv log and .state.pt go beside it; relative to where the command runs
resume: null                             # a checkpoint written by blendbench-train: continue that run (docs/copilot.md, "Resuming")
progress: true                           # show a progress bar: episodes, running 100-episode mean, ε
preset: paper                            # the preset's name (set by conf/preset/<name>.yaml; recorded in the metadata)
keep: best                               # the weights a run that misses the criterion keeps: best (the best 100-episode mean's) or last;
                                         # eval: (always) the best greedy evaluation's, below (blendbench/copilots/greedy_eval.py)
eval_interval: 10000                     # [ours] keep=eval: evaluate every 10k env steps, and once at the end
eval_episodes: 20                        # [ours] keep=eval: greedy episodes per evaluation
eval_seed: 1000000                       # [ours] keep=eval: evaluation episode k is reset with seed 1000000 + k (never a training episode's)
compile: false                           # torch.compile the update (faster updates, but ~5-10 s to compile; less from a warm cache)
pipeline: false                          # collect the next batch in a second (forked) process while this one trains: two cores,
                                         # the acting weights one batch behind (blendbench/copilots/collection.py)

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

# Double DQN (blendbench/copilots/double_dqn.py: torchrl's DQNLoss and HardUpdate, to the bit), Adam.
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
n_steps: 1                   # [paper] one-step TD targets; n > 1: torchrl's MultiStep n-step returns (blendbench/copilots/replay.py)
replay: uniform              # [paper] uniform replay; prioritized: torchrl's TensorDictPrioritizedReplayBuffer on the loss's td_error
priority_alpha: 0.6          # [ours, after Schaul et al.] prioritized replay: priority exponent
priority_beta: 0.4           # [ours, after Schaul et al.] prioritized replay: importance-weight exponent (fixed)

# Hydra's log and config of each run: out of the working directory, under ~/.local/state/blendbench
# (or $XDG_STATE_HOME/blendbench, or $BLENDBENCH_RUNS_DIR): see blendbench/run_dirs.py and docs/quickstart.md.
hydra:
  run:
    dir: ${blendbench_runs:}/runs/${now:%Y-%m-%d}/${now:%H-%M-%S-%f}
  sweep:
    dir: ${blendbench_runs:}/multirun/${now:%Y-%m-%d}/${now:%H-%M-%S-%f}
