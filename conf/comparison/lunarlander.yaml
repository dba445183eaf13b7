# env=lunarlander's comparison, the one `blendbench` runs with no +arbitrator=: the paper's conditions
# (conf/comparison/paper.yaml).
defaults:
  - paper
  - _self_
