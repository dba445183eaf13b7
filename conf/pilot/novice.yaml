# A novice pilot, fitted by: blendbench-calibrate pilot=novice target=paper_bl1 out=conf/pilot/novice.yaml
# Target: the paper's Table I, BL1 (six people alone, the last 30 of 100 episodes): crash_rate 0.91, success_rate 0.02, pad_rate 0.02, reward -183.7
# Fit (18 grid points, 500 calibration episodes each, seed 7, throttle 0.75): crash_rate 0.95, success_rate 0.048, pad_rate 0.026, reward -144.4; distance 1.47; every rate within 0.04 of its target
# The model and why: blendbench/pilots/novice.py; the search: blendbench/pilots/calibration.py.
name: novice
reaction_delay: 1
persistence: 0.89
motor_noise: 0.0
main_threshold: -0.95
