# IDA, interventional assistance (McMahan et al., NeurIPS 2024): the copilot's action a_r when
# mean over the 9 candidate pads g of sign(Q(s, a_r, g) - Q(s, a_h, g)) > margin, else the pilot's a_h.
# The expert is the task's: on env=lunarlander, Q(s, a, g) is the shipped trained pilot (blendbench-train
# agent=trained_pilot) with the pad's x set to g; on env=lunarlander_continuous, it is the continuous expert's critic,
# min of its two Q heads, of (s with the pad's x set to g, the command) (blendbench-train agent=lander_continuous_expert).
# The reachers' targets are no finite set of goals: ida refuses them.
# margin 0.99: the default of IDA's InterventionFunction (bmcmahan2016/IDA, intervention/functions.py),
# i.e. all 9 pads must prefer the copilot's action.
#   blendbench +arbitrator=ida pilot=surrogate
#   blendbench env=lunarlander_continuous +arbitrator=ida pilot=laggy
name: ida
margin: 0.99
expert: null     # a checkpoint path of the task's kind; null: blendbench/assets/trained_pilot.pt (lunarlander),
                 # blendbench/assets/lander_continuous_expert.pt (lunarlander_continuous)
