"""What the DDQN and SAC trainers share: lanes, evaluation keeper, training log, run files, interrupts, loading."""
