# @package _global_
# The paper's training, as it made the shipped copilots: conf/trainer/ddqn.yaml's values (and the agent's) as they are.
#   blendbench-train            (preset=paper is the default)
# It stays a file, though it only names itself: `preset=paper` is a documented command line (docs/copilot.md), and
# Hydra needs a file for each option of a group (it is also train.yaml's default preset).
preset: paper
