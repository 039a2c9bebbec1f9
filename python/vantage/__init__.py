"""vantage from Python: run episodes and campaigns, drive the loop step by step, plug in a policy.

The loops run in C++ (the GIL is released while they work); a policy written in Python is called
back with a State and returns one of its candidate views. See docs/python.md.
"""

from ._vantage import Env, GiveUp, Hypothesis, PolicyError, State, View, run_episode
from .results import Campaign, load_campaign

__all__ = [
    "Campaign",
    "Env",
    "GiveUp",
    "Hypothesis",
    "PolicyError",
    "State",
    "View",
    "load_campaign",
    "run_episode",
]
