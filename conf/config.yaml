# blendbench: evaluate shared-control conditions.
#   blendbench                                         the default comparison (every built-in arbitrator)
#   blendbench +arbitrator=abeta beta=0.5 pilot=laggy  one condition: the arbitrator is picked with +arbitrator=
#   blendbench +arbitrator=qblend alpha=0.3 pilot=noisy episodes=30   Reddy's Q-value blending
#   blendbench +arbitrator=hoai pilot=keyboard episodes=5   fly it yourself (arrow keys, in a window)
#   blendbench +arbitrator=abeta logger=rerun          record every episode (blendbench-view PATH opens it)
#   blendbench -m +arbitrator=abeta beta=0.1,0.5,0.9 pilot=noisy,laggy seed=0,1,2   a sweep
#   blendbench -m ... hydra/launcher=joblib            the sweep's jobs in parallel (the sweep extra)
#   blendbench env=lunarlander_continuous +arbitrator=blend beta=0.5 pilot=laggy   another task (docs/tasks.md)
defaults:
  - env: lunarlander      # the task: lunarlander, lunarlander_continuous, lunarreacher, lunarreacher_continuous
  - pilot: laggy
  - copilot: ${env}       # the task's own copilot (conf/copilot/<task>.yaml); or copilot=paper, reddy_laggy, ...
  - optional comparison: ${env}    # the conditions run when no +arbitrator= is given: the task's (conf/comparison/<task>.yaml), where it has one
  - logger: none     # logger=rerun records every episode for the Rerun viewer (docs/viewer.md)
  - _self_

seed: 0            # fixes every number: episode seeds, pilot noise, arbitrator coins, bootstrap
episodes: 100      # episodes per condition
last_n: null       # average only the last N episodes (the paper's protocol: episodes=100 last_n=30)
beta: 0.5          # Aβ: probability that the copilot's action is executed (+arbitrator=abeta); blend's weight on it (+arbitrator=blend)
alpha: 0.5         # qblend: Reddy's tolerance α (used by +arbitrator=qblend and the default comparison)
bootstrap: 10000   # resamples for the 95% bootstrap intervals
progress: true     # show a progress bar
lanes: 16          # episodes flown in lockstep (the same numbers as lanes=1, which flies them one at a time)

leaderboard:
  path: results/${env.name}.csv   # a user's board, one a task, relative to where the command runs: apart from the published
                                  # leaderboards/ (only blendbench-publish writes those), and ignored by the repo's .gitignore
  write: true     # false: no leaderboard row and no episode records (the table is still printed)
  episodes: true   # also write every episode's record as Parquet in <path stem>-episodes/ (docs/results.md)
  rows: true       # false: only the records, no row (a cluster's jobs, no lock across machines: docs/scaling.md)

# Hydra's log and config of each run: out of the working directory, under ~/.local/state/blendbench
# (or $XDG_STATE_HOME/blendbench, or $BLENDBENCH_RUNS_DIR): see blendbench/cli/run_dirs.py and docs/quickstart.md.
hydra:
  job:
    name: cli   # Hydra's log is cli.log (docs/quickstart.md), whichever module holds the entry point
  run:
    dir: ${blendbench_runs:}/runs/${now:%Y-%m-%d}/${now:%H-%M-%S-%f}
  sweep:
    dir: ${blendbench_runs:}/multirun/${now:%Y-%m-%d}/${now:%H-%M-%S-%f}
  callbacks:
    sweep_table:   # after a -m sweep: one table of every job's conditions (blendbench/cli/sweep_table.py)
      _target_: blendbench.cli.sweep_table.SweepTable
