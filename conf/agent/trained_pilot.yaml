# @package _global_
# The trained pilot: a DDQN that sees everything (the 9 values, pad included) and flies the real env alone
# (random terrain and pad, Equation 2 reward), as Reddy et al.'s optimal pilot was trained (reference/reddy-and-peers.md, section 2).
# The recipe is the paper copilot's (conf/train.yaml), which learns fastest here; Reddy used his copilot recipe for 500k steps.
#   blendbench-train agent=trained_pilot      writes blendbench/assets/trained_pilot.{pt,json,csv,state.pt}
#   blendbench pilot=trained / pilot.base=trained   flies it (conf/pilot/trained.yaml)
name: trained
observation: full
out: copilots/trained_pilot.pt   # ship=true: blendbench/assets/trained_pilot.pt
flat: false              # the real env
target_mean: null        # no criterion: train for the budget ...
keep: last               # ... and keep the last weights: the best 100-episode mean's snapshot flew far worse greedily (docs/reddy.md)
max_env_steps: 800000    # [ours] about 4 minutes on one core with compile=true
