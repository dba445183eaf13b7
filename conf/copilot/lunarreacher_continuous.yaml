# env=lunarreacher_continuous's copilot: SAC (torchrl), goal-blind (the paper view: no lander x, no target), trained on
# the continuous reacher with random hidden targets (blendbench-train agent=reacher_continuous_copilot; docs/copilot.md).
name: reacher_continuous
observation: paper
seed: 0
checkpoint: null      # null: blendbench/assets/reacher_continuous_copilot.pt; else a path
