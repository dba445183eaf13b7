# Adaptive Aβ (the paper's future work, Sec. VI): β moved every step by the team's recent progress
# (the team reward summed over the last second) and the pilot's workload (its own input rate, or a
# live signal such as a study's LSL heart rate). The rule, rate and bounds: blendbench/arbitrators/adaptive.py.
# One setting for every pilot, chosen before any run (no tuning per pilot).
#   blendbench +arbitrator=adaptive pilot=novice
name: adaptive
beta0: 0.5            # β at the start of every episode (the paper's middle setting)
rate: 0.005           # the most β moves a step from performance (0.25 a second)
window: 50            # steps in "recent" (one second at 50 frames/s)
progress_scale: 10.0  # team reward a second that counts as clear progress (tanh's scale)
workload: input_rate  # input_rate (the pilot's input rate) or a bound live signal's name
workload_gain: 0.3    # β added at full workload (W = 1), taken at none (W = 0)
workload_range: [0.0, 1.0]   # a live signal's values mapped onto workload 0..1 (e.g. [60, 100] for heart rate)
beta_min: 0.1
beta_max: 0.9
