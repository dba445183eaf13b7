# @package _global_
# Reddy et al.'s copilot for the noisy pilot: the 15-value reddy view, the noisy pilot in the loop (asked once per step,
# never blind), the executed action stored in replay, alpha=0.4 during training (Reddy's Table 2 cross-eval).
#   blendbench-train agent=reddy_noisy       writes blendbench/assets/reddy_noisy_copilot.{pt,json,csv,state.pt}
defaults:
  - reddy
  - /pilot: noisy
  - override /copilot: reddy_noisy
alpha: 0.4
