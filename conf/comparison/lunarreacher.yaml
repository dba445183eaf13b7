# env=lunarreacher's comparison: the paper's conditions, as the lander's (all act on discrete actions).
defaults:
  - paper
  - _self_
