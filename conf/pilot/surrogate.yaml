# IDA's surrogate pilot (McMahan et al., NeurIPS 2024, bmcmahan2016/IDA eval/pilots.py SurrogatePilot):
# the optimal pilot, corrupted through a two-state Markov switch that turns on with corruption_prob a step
# and off with restore_prob (0.1 and 0.1 there: about half the steps corrupted). While on, `noise` is a
# uniform random action of the task's space and `lag` repeats the last action (reference/reddy-and-peers.md, section 8).
#   blendbench pilot=surrogate pilot.corruption=lag
name: surrogate
corruption: noise      # noise | lag
corruption_prob: 0.1   # off -> on, a step (IDA's)
restore_prob: 0.1      # on -> off, a step (IDA's)
base: optimal          # the pilot it corrupts
