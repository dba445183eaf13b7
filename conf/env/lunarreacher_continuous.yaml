# The continuous Lunar Reacher (blendbench/LunarReacherContinuous-v0): reach a hidden target, gymnasium's continuous
# [main, lateral] command as the action (docs/tasks.md).
id: blendbench/LunarReacherContinuous-v0
name: lunarreacher_continuous   # the task (blendbench/tasks.py): the leaderboard's env column and file
max_steps: 1000      # truncation (timeout): the target not reached
scoring: blendbench  # end rewards: blendbench (-100 crash, +100 reached) or yoneda (+1000 reached)
pilot_settings:      # the task's published pilot settings (Yoneda et al. 2023's code; pilot.lag_prob=... overrides)
  lag_prob: 0.85     # laggy
  noise: uniform     # noisy: a uniform random action ...
  noise_prob: 0.6    # ... with this probability
