# blendbench-calibrate: fit a simulated pilot to people's solo rates and write its pilot YAML (blendbench/pilots/calibration.py).
#   blendbench-calibrate pilot=novice target=paper_bl1 out=conf/pilot/novice.yaml   the shipped novice, fitted to the paper's BL1
#   blendbench-calibrate pilot=novice target=path/to/study out=my_novice.yaml        a study folder's own BL1 trials (the last 30 episodes each)
#   blendbench-calibrate grid=tiny episodes=10                                       a quick try: 2 grid points, writes novice.yaml here
defaults:
  - pilot: novice    # the pilot to fit (conf/pilot/): novice, the only one with a search grid; its YAML is the starting point
  - _self_

target: paper_bl1    # the rates to fit: paper_bl1 (the paper's Table I, BL1), or a study folder (blendbench-study run's dir)
episodes: 500        # calibration episodes a grid point
seed: 7              # the calibration episodes' seed; keep it off the seed you check the fitted pilot with
grid: full           # the search grid: full, or tiny (for a quick try)
out: null            # the YAML to write, relative to where the command runs; null: <pilot>.yaml here
throttle: 0.75       # the lander's main-engine throttle the pilot is fitted with (the env's own default)

# Hydra's log and config of each run: out of the working directory, under ~/.local/state/blendbench
# (or $XDG_STATE_HOME/blendbench, or $BLENDBENCH_RUNS_DIR): see blendbench/cli/run_dirs.py and docs/quickstart.md.
hydra:
  run:
    dir: ${blendbench_runs:}/runs/${now:%Y-%m-%d}/${now:%H-%M-%S-%f}
  sweep:
    dir: ${blendbench_runs:}/multirun/${now:%Y-%m-%d}/${now:%H-%M-%S-%f}
