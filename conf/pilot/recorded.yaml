# Replays a recorded trial's pilot actions, episode by episode, on the same seeds (open loop).
#   blendbench pilot=recorded pilot.dataset=study/P01/BL1-v0 seed=<the trial's seed> +arbitrator=abeta
name: recorded
dataset: null   # a trial folder written by blendbench-study run
