# @package _global_
# The goal-blind continuous reacher copilot: SAC (torchrl's SACLoss, blendbench/copilots/sac/train.py) on the Lunar Reacher
# itself, random targets hidden from it: it sees the paper view (7 values: no lander x, no target), so it learns what
# a goal-blind policy can: fly stably, stay up, don't crash. The recipe is conf/trainer/sac.yaml's.
#   blendbench-train agent=reacher_continuous_copilot    writes blendbench/assets/reacher_continuous_copilot.{pt,json,csv}
defaults:
  - override /trainer: sac
task: lunarreacher_continuous  # blendbench/tasks.py: the Lunar Reacher with continuous actions
name: reacher_continuous
flat: false               # the reacher has no flat variant
max_env_steps: 100000     # [ours] cap: 25k updates, 5-15 minutes on one (shared) core here
target_mean: null         # [ours] no criterion: train for the budget, keep the best greedy evaluation
