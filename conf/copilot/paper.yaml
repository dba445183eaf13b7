# The paper's copilot: DDQN 32-64-32-16, trained in the flat variant with the lander's x hidden.
name: paper
observation: paper    # what it sees: the state without the lander's x (7 values)
checkpoint: null      # null: the shipped blendbench/assets/paper_copilot.pt; else a path
