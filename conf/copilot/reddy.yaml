# Reddy et al.'s copilot trained with the pilot that flies: reddy_<pilot> (docs/reddy.md).
# One multirun line then pairs each pilot with its own copilot:
#   blendbench -m +arbitrator=qblend copilot=reddy pilot=laggy,noisy alpha=0.3,0.7
name: reddy_${pilot.name}
observation: reddy
checkpoint: null      # null: the shipped blendbench/assets/reddy_<pilot>_copilot.pt
