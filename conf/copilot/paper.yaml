# The paper's copilot: DDQN 32-64-32-16, trained in the flat variant with the lander's x hidden.
name: paper
observation: paper    # what it sees: the state without the lander's x (7 values)
seed: 0             # the training seed of the shipped copilot: 0 (paper_copilot.pt) or 1..4 (paper_seed<k>_copilot.pt)
checkpoint: null      # null: the shipped one of that seed; else a path (then `seed` only labels it)
