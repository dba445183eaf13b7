# @package _global_
# The goal-blind copilot of the discrete Lunar Reacher: the paper copilot's network and 7-value view (no lander x,
# no target), flying the reacher alone (the real terrain, a random target each episode, hidden from it).
#   blendbench-train agent=reacher_copilot preset=fast   made the shipped blendbench/assets/reacher_copilot.{pt,json,csv,state.pt}
#   blendbench copilot=reacher                  flies with it (conf/copilot/reacher.yaml)
defaults:
  - override /copilot: reacher
task: lunarreacher
flat: false              # the reacher's own terrain, as it is evaluated
target_mean: null        # no criterion: the paper's 180 is the lander's scale; train for the budget ...
keep: eval               # ... and keep the best greedy evaluation's weights
eval_interval: 25000     # [ours]
eval_episodes: 50        # [ours] the targets are random: 50 episodes, not 20
max_env_steps: 600000    # [ours]
