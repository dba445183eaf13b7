"""Soft Actor-Critic: the continuous copilots and expert (`actor.py`), and their torchrl training (`train.py`)."""
