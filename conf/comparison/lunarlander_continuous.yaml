# env=lunarlander_continuous's comparison: the continuous one (conf/comparison/continuous.yaml).
defaults:
  - continuous
  - _self_
