# The modified Lunar Lander (blendbench/LunarLander-v0), evaluated with random terrain and pad.
id: blendbench/LunarLander-v0
name: lunarlander    # the leaderboard's env column
flat: false          # true: the training variant (flat ground, -100|y| distance term)
throttle: 0.75       # engine throttle magnitude, as in Reddy's code (main 87.5%, side 75% power)
max_steps: 1000      # truncation (timeout): neither crash nor success
