# env=lunarlander_continuous's copilot: SAC (torchrl), goal-blind (the paper view: no lander x, no pad), trained on the
# continuous lander's flat variant (blendbench-train agent=lander_continuous_copilot; docs/copilot.md).
name: lander_continuous
observation: paper
seed: 0
checkpoint: null      # null: blendbench/assets/lander_continuous_copilot.pt; else a path
