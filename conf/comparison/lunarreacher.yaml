# env=lunarreacher's comparison: the lander's default conditions (all six act on discrete actions).
defaults:
  - default
  - _self_
