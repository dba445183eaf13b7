# @package _global_
# The goal-blind copilot of the discrete Lunar Reacher: the paper copilot's network and 7-value view (no lander x,
# no target), flying the reacher alone (the real terrain, a random target each episode, hidden from it). It learns
# what a goal-blind policy can: fly stably at the targets' heights without crashing (docs/copilot.md).
#   blendbench-train agent=reacher_copilot preset=fast
#       remakes the shipped blendbench/assets/reacher_copilot.{pt,json,csv,state.pt}, bit for bit (docs/copilot.md, "The reacher's copilot")
#   blendbench env=lunarreacher                          flies with it (conf/copilot/lunarreacher.yaml; copilot=reacher is the same)
# The preset is given on the command line (an agent cannot choose it); the paper preset trains it too, ~2.7x slower.
defaults:
  - override /copilot: reacher
task: lunarreacher
flat: false              # the reacher's own terrain, as it is evaluated
target_mean: null        # no criterion (the paper's 180 is the lander's scale): train for the budget ...
keep: eval               # ... and keep the weights of the best greedy evaluation (its return: the reacher's own scale)
eval_interval: 25000     # [ours] every 25k env steps
eval_episodes: 50        # [ours] the targets are random: 50 episodes, not 20
max_env_steps: 600000    # [ours] the evaluations level off from ~300k (experiments/results/reacher_copilot.json's run)
