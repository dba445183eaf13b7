# The modified Lunar Lander (blendbench/LunarLander-v0), evaluated with random terrain and pad.
id: blendbench/LunarLander-v0
name: lunarlander    # the task (blendbench/tasks.py): the leaderboard's env column and file
flat: false          # true: the training variant (flat ground, -100|y| distance term)
throttle: 0.75       # engine throttle magnitude, as in Reddy's code (main 87.5%, side 75% power)
max_steps: 1000      # truncation (timeout): neither crash nor success
scoring: blendbench  # end rewards: blendbench (-100 crash, +100 at rest: gymnasium's and Reddy's) or yoneda (+1000 at rest on the pad only)
