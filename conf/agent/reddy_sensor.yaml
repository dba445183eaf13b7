# @package _global_
# Reddy et al.'s copilot for the sensor pilot: the 15-value reddy view, the sensor pilot in the loop (asked once per step,
# never blind), the executed action stored in replay, alpha=0 during training (Reddy's Table 2 cross-eval):
# with alpha 0 the copilot explores epsilon-greedy on its own Q-values, as in Reddy's code.
#   blendbench-train agent=reddy_sensor       writes blendbench/assets/reddy_sensor_copilot.{pt,json,csv,state.pt}
defaults:
  - reddy
  - /pilot: sensor
  - override /copilot: reddy_sensor
alpha: 0.0
