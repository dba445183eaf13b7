# @package _global_
# Reddy et al.'s copilot for the noop pilot: the 15-value reddy view, the noop pilot in the loop (asked once per step,
# never blind), the executed action stored in replay, alpha=0 during training (Reddy's Table 2 cross-eval):
# with alpha 0 the copilot explores epsilon-greedy on its own Q-values, as in Reddy's code.
#   blendbench-train agent=reddy_noop       writes blendbench/assets/reddy_noop_copilot.{pt,json,csv,state.pt}
defaults:
  - reddy
  - /pilot: noop
  - override /copilot: reddy_noop
alpha: 0.0
