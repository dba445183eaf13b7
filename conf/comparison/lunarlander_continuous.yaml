# env=lunarlander_continuous's comparison: the continuous one (conf/comparison/continuous.yaml) and IDA, whose
# continuous critic is the goal-seeing SAC expert's (blendbench/experts/ida.py; the reacher has no finite goal set).
conditions:
  - {name: bl}
  - {name: ai}
  - {name: hoai}
  - {name: abeta, beta: 0.3}
  - {name: abeta, beta: 0.5}
  - {name: abeta, beta: 0.7}
  - {name: blend, beta: 0.3}
  - {name: blend, beta: 0.5}
  - {name: blend, beta: 0.7}
  - {name: ida, margin: 0.99, expert: null}
