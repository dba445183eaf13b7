# @package _global_
# The paper's copilot (Singh & Heard 2023): the values of conf/train.yaml as they are.
#   blendbench-train            (agent=paper_copilot is the default)
