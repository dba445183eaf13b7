# @package _global_
# The goal-blind continuous reacher copilot: SAC (torchrl's SACLoss, blendbench/copilots/sac.py) on the Lunar Reacher
# itself, random targets hidden from it: it sees the paper view (7 values: no lander x, no target), so it learns what
# a goal-blind policy can: fly stably, stay up, don't crash. Every SAC setting is set here (sac_settings.py);
# train.yaml's DDQN-only keys (eps_*, loss, n_steps, preset, ...) do not apply and are refused if changed.
#   blendbench-train agent=reacher_continuous_copilot    writes blendbench/assets/reacher_continuous_copilot.{pt,json,csv}
# Sources: [cleanrl] CleanRL's sac_continuous_action.py defaults; [zoo] rl-baselines3-zoo hyperparams/sac.yml,
# LunarLanderContinuous; [ours] chosen here (measured on this machine, docs/copilot.md).
algorithm: sac
task: lunarreacher_continuous  # blendbench/tasks.py: the Lunar Reacher with continuous actions
name: reacher_continuous
observation: paper
out: blendbench/assets/${name}${seed_suffix:${seed}}_copilot.pt   # the checkpoint; its .json metadata and .csv log go beside it
flat: false               # the reacher has no flat variant
max_env_steps: 100000     # [ours] cap: 25k updates, 5-15 minutes on one (shared) core here
target_mean: null         # [ours] no criterion: train for the budget, keep the best greedy evaluation
hidden: [64, 64]          # [ours] actor and each Q head: 2x64 ReLU
gamma: 0.99               # [cleanrl, zoo]
tau: 0.01                 # [zoo] Polyak factor of the target Q heads, every update
lr: 0.001                 # [ours] Adam, actor, Q heads and alpha
alpha_init: 1.0           # [zoo, cleanrl] initial entropy coefficient, then tuned to the target entropy -2
batch_size: 512           # [ours] transitions per update (CleanRL, zoo: 256): as cheap an update here, fewer of them
buffer_size: 300000       # [ours] every frame of the run
learning_starts: 5120     # [ours] uniform random actions for the first frames; updates start then
num_envs: 8               # landers stepped in lockstep
frames_per_batch: 64      # 8 steps of each lander between update rounds
updates_per_batch: 16     # [ours] 0.25 updates per env step (SB3's DQN train_freq 4): the 15-minute budget
keep: eval                # keep the weights of the best greedy evaluation (continuous_eval.py) ...
eval_interval: 10000      # ... every 10k env steps, and once at the end ...
eval_episodes: 20         # ... of 20 greedy episodes of the reacher ...
eval_seed: 1000000        # ... episode k reset with seed 1000000 + k (never a training episode's)
