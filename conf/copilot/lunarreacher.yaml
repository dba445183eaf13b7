# env=lunarreacher's copilot: DDQN, goal-blind (the paper view: no lander x, no target), trained on the discrete
# reacher with random hidden targets (blendbench-train agent=reacher_copilot preset=fast; docs/copilot.md). copilot=reacher is the same.
name: reacher
observation: paper
seed: 0
checkpoint: null      # null: blendbench/assets/reacher_copilot.pt; else a path
