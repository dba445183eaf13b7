# The continuous Lunar Lander (blendbench/LunarLanderContinuous-v0): the same random pad and terrain, gymnasium's
# continuous [main, lateral] command as the action (docs/tasks.md).
id: blendbench/LunarLanderContinuous-v0
name: lunarlander_continuous   # the task (blendbench/tasks.py): the leaderboard's env column and file
flat: false          # true: the training variant (flat ground, -100|y| distance term)
max_steps: 1000      # truncation (timeout): neither crash nor success
scoring: blendbench  # end rewards: blendbench (-100 crash, +100 at rest) or yoneda (+1000 at rest on the pad only)
pilot_settings:      # the task's published pilot settings (Yoneda et al. 2023's code; pilot.lag_prob=... overrides)
  lag_prob: 0.85     # laggy
  noise: uniform     # noisy: a uniform random action ...
  noise_prob: 0.3    # ... with this probability
