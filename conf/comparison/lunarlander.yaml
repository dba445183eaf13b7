# env=lunarlander's comparison: the default one (conf/comparison/default.yaml).
defaults:
  - default
  - _self_
