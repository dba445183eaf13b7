"""Double DQN: the discrete copilots and the trained pilot (`copilot.py`), and their torchrl training (`train.py`)."""
