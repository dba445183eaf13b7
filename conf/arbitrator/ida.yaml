# IDA, interventional assistance (McMahan et al., NeurIPS 2024): the copilot's action a_r when
# mean over the 9 candidate pads g of sign(Q(s, a_r, g) - Q(s, a_h, g)) > margin, else the pilot's a_h.
# Q(s, a, g) is the shipped trained pilot (blendbench-train agent=trained_pilot) with the pad's x set to g.
# margin 0.99: the default of IDA's InterventionFunction (bmcmahan2016/IDA, intervention/functions.py),
# i.e. all 9 pads must prefer the copilot's action.
#   blendbench +arbitrator=ida pilot=surrogate
name: ida
margin: 0.99
expert: null     # a checkpoint path; null: blendbench/assets/trained_pilot.pt
