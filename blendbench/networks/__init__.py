"""The networks that act in blendbench, below every part that uses them.

`network.py`: fully connected ReLU networks in torch and their numpy forward
pass; `checkpoint.py`: their `.pt` + `.json` checkpoint files. The copilots,
the trained pilot and the cloned pilot all build, save and load through these.
"""
