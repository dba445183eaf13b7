# @package _global_
# The continuous lander's expert: SAC (torchrl's SACLoss, blendbench/copilots/sac.py) on the real continuous lander
# (random terrain and pad), seeing the full view (all 9 values, the pad's x included), as the discrete lander's
# trained pilot (agent=trained_pilot) sees it. It is IDA's goal-conditioned expert on continuous commands
# (blendbench/experts/ida.py): its critic min(Q0, Q1) with the pad's x set to each candidate pad is Q(s, a, g).
# The recipe is the continuous copilot's (lander_continuous_copilot.yaml) but for the view, the variant and the budget.
#   blendbench-train agent=lander_continuous_expert     writes blendbench/assets/lander_continuous_expert.{pt,json,csv}
# Sources: [cleanrl] CleanRL's sac_continuous_action.py defaults; [zoo] rl-baselines3-zoo hyperparams/sac.yml,
# LunarLanderContinuous; [ours] chosen here (measured on this machine, docs/copilot.md).
algorithm: sac
task: lunarlander_continuous   # blendbench/tasks.py: the lander with continuous actions
name: lander_continuous_expert
observation: full         # all 9 values: it sees the pad
out: blendbench/assets/${name}${seed_suffix:${seed}}.pt   # the checkpoint; its .json metadata and .csv log go beside it
flat: false               # the real task: random terrain and pad
max_env_steps: 240000     # [ours] cap: 60k updates, about 12 minutes on one (shared) core here
target_mean: null         # [ours] no criterion: train for the budget, keep the best greedy evaluation
hidden: [64, 64]          # [ours] actor and each Q head: 2x64 ReLU
gamma: 0.99               # [cleanrl, zoo]
tau: 0.01                 # [zoo] Polyak factor of the target Q heads, every update
lr: 0.001                 # [ours] Adam, actor, Q heads and alpha
alpha_init: 1.0           # [zoo, cleanrl] initial entropy coefficient, then tuned to the target entropy -2
batch_size: 512           # [ours] transitions per update (CleanRL, zoo: 256)
buffer_size: 300000       # [ours] every frame of the run
learning_starts: 5120     # [ours] uniform random actions for the first frames; updates start then
num_envs: 8               # landers stepped in lockstep
frames_per_batch: 64      # 8 steps of each lander between update rounds
updates_per_batch: 16     # [ours] 0.25 updates per env step
keep: eval                # keep the weights of the best greedy evaluation (continuous_eval.py) ...
eval_interval: 20000      # ... every 20k env steps, and once at the end ...
eval_episodes: 20         # ... of 20 greedy episodes of the real task ...
eval_seed: 1000000        # ... episode k reset with seed 1000000 + k (never a training episode's)
