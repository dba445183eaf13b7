# A trained pilot: a DDQN that sees the pad, greedy on its Q-values (blendbench-train agent=trained_pilot).
#   blendbench pilot=trained +arbitrator=bl          alone
#   blendbench pilot=laggy pilot.base=trained        as the pilot that noisy and laggy corrupt (the default base is optimal)
name: trained
checkpoint: null   # null: the shipped blendbench/assets/trained_pilot.pt; else a path
