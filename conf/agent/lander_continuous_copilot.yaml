# @package _global_
# The goal-blind continuous lander copilot: SAC (torchrl's SACLoss, blendbench/copilots/sac/train.py) on the continuous
# lander's flat training variant (flat ground, distance term -100|y|), seeing the paper view (7 values: no lander x, no pad),
# so that it learns to land anywhere, as the paper's DDQN copilot. The recipe is conf/trainer/sac.yaml's.
#   blendbench-train agent=lander_continuous_copilot     writes blendbench/assets/lander_continuous_copilot.{pt,json,csv}
defaults:
  - override /trainer: sac
task: lunarlander_continuous   # blendbench/tasks.py: the lander with continuous actions
name: lander_continuous
flat: true                # the training variant
max_env_steps: 160000     # [ours] cap: 40k updates, 5-15 minutes on one (shared) core here
target_mean: 200.0        # [ours] criterion: the last 100 training episodes (stochastic actions, flat variant) average 200
