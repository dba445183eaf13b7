# @package _global_
# Reddy et al.'s copilot for the laggy pilot: the 15-value reddy view, the laggy pilot in the loop (asked once per step,
# never blind), the executed action stored in replay, alpha=0.7 during training (Reddy's Table 2 cross-eval).
#   blendbench-train agent=reddy_laggy       writes blendbench/assets/reddy_laggy_copilot.{pt,json,csv,state.pt}
defaults:
  - reddy
  - /pilot: laggy
  - override /copilot: reddy_laggy
alpha: 0.7
