# Reddy et al.'s copilot trained with the sensor pilot in the loop (blendbench-train agent=reddy_sensor, docs/reddy.md).
#   blendbench copilot=reddy_sensor pilot=sensor +arbitrator=qblend alpha=...
name: reddy_sensor
observation: reddy    # the 9 values with the pad's x set to 0, then a one-hot of the pilot's action (15 values)
seed: 0             # the training seed: 0 (reddy_sensor_copilot.pt) or 1..4 (reddy_sensor_seed<k>_copilot.pt)
checkpoint: null      # null: the shipped blendbench/assets/reddy_sensor[_seed<k>]_copilot.pt; else a path
