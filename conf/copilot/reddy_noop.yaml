# Reddy et al.'s copilot trained with the noop pilot in the loop (blendbench-train agent=reddy_noop, docs/reddy.md).
#   blendbench copilot=reddy_noop pilot=noop +arbitrator=qblend alpha=...
name: reddy_noop
observation: reddy    # the 9 values with the pad's x set to 0, then a one-hot of the pilot's action (15 values)
seed: 0             # the training seed: 0 (reddy_noop_copilot.pt) or 1..4 (reddy_noop_seed<k>_copilot.pt)
checkpoint: null      # null: the shipped blendbench/assets/reddy_noop[_seed<k>]_copilot.pt; else a path
