# env=lunarlander's copilot: the paper's (conf/copilot/paper.yaml).
defaults:
  - paper
  - _self_
