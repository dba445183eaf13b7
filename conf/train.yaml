# blendbench-train: train an agent with torchrl: DDQN (blendbench/copilots/ddqn/, docs/copilot.md, docs/reddy.md) or SAC (copilots/sac/).
#   blendbench-train                             train the paper copilot: writes copilots/paper_copilot.{pt,json,csv,state.pt} here
#   blendbench-train seed=1                      another training seed: copilots/paper_seed1_copilot.*
#   blendbench-train seed=1 out=runs/seed1.pt    another seed, somewhere else
#   blendbench-train agent=trained_pilot         the trained pilot (sees the pad, real env): copilots/trained_pilot.*
#   blendbench-train agent=reddy_laggy           Reddy's copilot for the laggy pilot (also reddy_noisy, reddy_noop, reddy_sensor)
#   blendbench-train agent=reacher_copilot preset=fast   the discrete Lunar Reacher's goal-blind copilot: copilots/reacher_copilot.*
#   blendbench-train preset=fast                the same copilot (network, env, view, criterion), trained faster (conf/preset/fast.yaml, benchmarks/README.md)
#   blendbench-train agent=reddy_noop keep=eval  keep the weights of the best greedy evaluation on held-out seeds (docs/copilot.md)
#   blendbench-train agent=reddy_laggy resume=copilots/reddy_laggy_copilot.pt max_env_steps=500000   continue a run
#   blendbench-train seed=0 ship=true            remake the shipped copilot: replaces blendbench/assets/paper_copilot.* in the package
#   blendbench-train agent=lander_continuous_copilot    a goal-blind continuous copilot, trained with SAC (also reacher_continuous_copilot)
# Below: what every agent has; the trainer's schema (conf/trainer/ddqn.yaml: the paper copilot's values, or conf/trainer/sac.yaml,
# which a SAC agent picks) holds the rest; an `agent` (conf/agent/) overrides the ones its recipe changes.
defaults:
  - copilot: paper    # the copilot's name and observation view (its `checkpoint` is not read by training)
  - _self_
  - trainer: ddqn     # the training schema: ddqn (conf/trainer/ddqn.yaml), or sac, which the continuous agents pick
  - agent: paper_copilot   # what to train: paper_copilot, trained_pilot, reddy_laggy, reddy_noisy, reddy_noop, reddy_sensor, reacher_copilot,
                           # lander_continuous_copilot, reacher_continuous_copilot, lander_continuous_expert (SAC: blendbench/copilots/sac/)
  - preset: paper          # how fast a DDQN agent learns: paper (these values, which made the shipped copilots) or fast (conf/preset/)

seed: 0                                  # fixes torch (init, replay sampling), numpy (ε-greedy, pilots) and the env resets
name: ${copilot.name}                    # the agent's name (in its metadata)
observation: ${copilot.observation}      # what it sees: paper (7 values), reddy (15, needs a pilot), full (9, the pilot's view)
out: copilots/${name}${seed_suffix:${seed}}_copilot.pt  # the checkpoint (seed k > 0: <name>_seed<k>_copilot.pt), relative to where the command runs; its .json metadata, .csv log and .state.pt go beside it
ship: false                              # true: write out's file name into the installed package's blendbench/assets/, replacing the shipped checkpoint (docs/copilot.md)
progress: true                           # show a progress bar of env steps toward max_env_steps, with the episodes, the 100-episode mean and ε; false also quiets torchrl's log lines

# Hydra's log and config of each run: out of the working directory, under ~/.local/state/blendbench
# (or $XDG_STATE_HOME/blendbench, or $BLENDBENCH_RUNS_DIR): see blendbench/cli/run_dirs.py and docs/quickstart.md.
hydra:
  job:
    name: cli   # Hydra's log is cli.log (docs/quickstart.md), whichever module holds the entry point
  run:
    dir: ${blendbench_runs:}/runs/${now:%Y-%m-%d}/${now:%H-%M-%S-%f}
  sweep:
    dir: ${blendbench_runs:}/multirun/${now:%Y-%m-%d}/${now:%H-%M-%S-%f}
