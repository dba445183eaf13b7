# @package _global_
# The paper's copilot (Singh & Heard 2023): the values of conf/train.yaml and conf/trainer/ddqn.yaml as they are.
#   blendbench-train            (agent=paper_copilot is the default)
# Nothing to set, but the file stays: `agent=paper_copilot` is a documented command line (docs/copilot.md), and Hydra
# needs a file for each option of a group (it is also train.yaml's default agent).
