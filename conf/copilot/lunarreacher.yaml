# env=lunarreacher's copilot (the `copilot: ${env}` default of conf/config.yaml picks this file by the task's name):
# conf/copilot/reacher.yaml's, which `copilot=reacher` also names (docs/copilot.md).
defaults:
  - reacher
  - _self_
