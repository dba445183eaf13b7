# Sees the pad: gymnasium's heuristic lander aimed at the pad's x, mapped to the 6 actions.
name: optimal
main_threshold: -0.5   # main engine on when the heuristic's main command exceeds this (blendbench's tuning)
steer_deadband: 0.5    # steer when |lateral command| exceeds this (gymnasium's side-engine threshold)
