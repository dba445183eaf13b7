# Reddy et al.'s copilot trained with the noisy pilot in the loop (blendbench-train agent=reddy_noisy, docs/reddy.md).
#   blendbench copilot=reddy_noisy pilot=noisy +arbitrator=qblend alpha=...
name: reddy_noisy
observation: reddy    # the 9 values with the pad's x set to 0, then a one-hot of the pilot's action (15 values)
checkpoint: null      # null: the shipped blendbench/assets/reddy_noisy_copilot.pt; else a path
