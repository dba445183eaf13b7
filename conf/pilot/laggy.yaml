# Reddy et al.'s laggy pilot: repeats its previous action with p=lag_prob, else asks the optimal pilot.
# Source: Reddy's public notebook (lag_prob=0.8); AvE and the diffusion copilot use 0.85.
name: laggy
lag_prob: 0.8
base: optimal        # the pilot it corrupts
