# Reddy et al.'s copilot trained with the noisy pilot in the loop (blendbench-train agent=reddy_noisy, docs/reddy.md).
#   blendbench copilot=reddy_noisy pilot=noisy +arbitrator=qblend alpha=...
name: reddy_noisy
observation: reddy    # the 9 values with the pad's x set to 0, then a one-hot of the pilot's action (15 values)
seed: 0             # the training seed: 0 (reddy_noisy_copilot.pt) or 1..4 (reddy_noisy_seed<k>_copilot.pt)
checkpoint: null      # null: the shipped blendbench/assets/reddy_noisy[_seed<k>]_copilot.pt; else a path
