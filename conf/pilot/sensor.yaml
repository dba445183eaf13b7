# Reddy et al.'s sensor pilot: steers towards the pad when it is more than `threshold` away, never fires the main engine.
name: sensor
threshold: 0.1
