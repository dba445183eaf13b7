# Reddy et al.'s copilot trained with the pilot that flies: reddy_<pilot> (docs/reddy.md).
# One multirun line then pairs each pilot with its own copilot:
#   blendbench -m +arbitrator=qblend copilot=reddy pilot=laggy,noisy alpha=0.3,0.7
name: reddy_${pilot.name}
observation: reddy
seed: 0             # the training seed: 0 (reddy_<pilot>_copilot.pt) or 1..4 (reddy_<pilot>_seed<k>_copilot.pt)
checkpoint: null      # null: the shipped blendbench/assets/reddy_<pilot>[_seed<k>]_copilot.pt
