# blendbench-study run: the paper's human study (Singh & Heard 2023, §III.B.3) for one participant.
#   blendbench-study run participant=P01                         a person at the keyboard
#   blendbench-study run participant=P01 'physio.streams=[{name: BioHarness}]'
#   blendbench-study run participant=S01 pilot=laggy break_s=0 confirm_start=false   a simulated participant (try-out)
# Running it again resumes at the participant's first unfinished trial.
defaults:
  - env: lunarlander      # the task (docs/tasks.md); env=lunarreacher flies the study on the reacher
  - pilot: keyboard
  - copilot: ${env}       # the task's own copilot (conf/copilot/<task>.yaml)
  - _self_

participant: ???          # P01, P02, ...: the number picks the participant's row of the Latin square
dir: study                # the study folder (relative to where the command runs); one folder per participant
seed: 0                   # fixes every trial's episodes; every participant meets the same episodes in a condition
episodes: 100             # episodes per trial (the paper: 100)
training_episodes: 100    # the training block before BL1 (the paper: 100)
break_s: 300              # the timed break before each trial with a person (the paper: 5 minutes)
confirm_start: true       # the experimenter presses Enter to start each trial with a person
progress: true            # a progress bar per trial
experimenter: ""          # who ran the study (the Minari datasets' author)
source: auto              # recordings' `source`: auto = human for pilot=keyboard, else simulated; `simulated` forces it

tlx:
  pairwise: true          # also ask NASA-TLX's 15 pairwise comparisons (the weighted TLX)

physio:
  streams: []             # LSL streams to record, e.g. [{name: BioHarness}], [{type: Physio}], [{name: blendbench-physio-sim}]
  resolve_timeout_s: 5    # how long to look for each stream when the session starts

# The trials in the paper's order. `counterbalance: true` trials keep their places, in the participant's
# Latin-square order. `human: false`: the copilot flies alone (a no-input pilot; no window, TLX or physiology).
# `practice: true`: recorded, but not a condition of the analysis. `tlx` defaults to `human` and not `practice`.
# The training block's arbitrator is not given in the paper: BL (solo) here.
trials:
  - {name: training, arbitrator: {name: bl}, episodes: "${training_episodes}", practice: true}
  - {name: BL1, arbitrator: {name: bl}}
  - {name: HoAI, arbitrator: {name: hoai}}
  - {name: A0.3, arbitrator: {name: abeta, beta: 0.3}, counterbalance: true}
  - {name: A0.5, arbitrator: {name: abeta, beta: 0.5}, counterbalance: true}
  - {name: A0.7, arbitrator: {name: abeta, beta: 0.7}, counterbalance: true}
  - {name: BL2, arbitrator: {name: bl}}
  - {name: AI, arbitrator: {name: ai}, human: false}

hydra:
  run:
    dir: ${dir}/${participant}/sessions/${now:%Y-%m-%d_%H-%M-%S}   # each session's config and log
  job:
    name: cli   # Hydra's log is cli.log, as for the other commands
    chdir: false
