# Reddy et al.'s noisy pilot: two independent corruptions of the optimal pilot's action,
# main engine flipped with p=noise_prob, steering switched with p=noise_prob.
# Source: Reddy's public notebook (noise_prob=0.15); AvE and the diffusion copilot use 0.3 (one draw).
name: noisy
noise_prob: 0.15
base: optimal        # the pilot it corrupts
