# @package _global_
# The paper's training, as it made the shipped copilots: conf/train.yaml's values (and the agent's) as they are.
#   blendbench-train            (preset=paper is the default)
preset: paper
