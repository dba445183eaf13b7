# A behaviour-cloned copy of a recorded pilot, flying closed loop (train it with blendbench-study clone).
#   blendbench pilot=cloned pilot.model=clones/P01.pt +arbitrator=abeta
name: cloned
model: null     # the .pt written by blendbench-study clone (its .json beside it)
