# Sees the goal: gymnasium's heuristic lander aimed at the pad's x (or the reacher's target), mapped to the 6 actions;
# on a continuous task its command, the main value moved up by -main_threshold (docs/concepts.md, "Pilots on every task").
name: optimal
main_threshold: -0.5   # main engine on when the heuristic's main command exceeds this (blendbench's tuning)
steer_deadband: 0.5    # steer when |lateral command| exceeds this (gymnasium's side-engine threshold)
