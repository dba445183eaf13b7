# The goal-blind copilot of the discrete Lunar Reacher (env=lunarreacher's own, conf/copilot/lunarreacher.yaml, by its name): DDQN
# 32-64-32-16, trained alone on the reacher with random hidden targets (blendbench-train agent=reacher_copilot preset=fast).
name: reacher
observation: paper    # what it sees: the state without the lander's x and without the target (7 values)
seed: 0               # the training seed of the shipped copilot (reacher_copilot.pt)
checkpoint: null      # null: the shipped one; else a path
