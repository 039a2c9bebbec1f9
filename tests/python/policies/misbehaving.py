"""Policies that fail on purpose, for the tests of what a failing Python policy does."""

import time


class First:
    """The first candidate, always (a valid, quick policy)."""

    name = "first"

    def choose(self, state):
        return state.candidates[0]


class RaisesOnSeed1:
    name = "raises_on_seed_1"

    def choose(self, state):
        if state.seed == 1:
            raise ValueError(f"boom at step {state.step} of seed 1")
        return state.candidates[0]


class SleepsOnSeed1:
    """Sleeps on seed 1, the seed whose episode RaisesOnSeed1 shows to reach choose() (an
    episode whose first view makes the belief certain never asks its policy)."""

    name = "sleeps_on_seed_1"

    def choose(self, state):
        if state.seed == 1:
            time.sleep(3600)
        return state.candidates[0]


class ReturnsNone:
    def choose(self, state):
        return None


class ReturnsInt:
    def choose(self, state):
        return 0


class ReturnsVisited:
    """The view the robot stands at: observed already, so never a candidate."""

    def choose(self, state):
        return state.current


class Uncallable:
    choose = 3


class NeedsGainsNotBool:
    needs_gains = "yes"

    def choose(self, state):
        return state.candidates[0]


class RaisesInInit:
    def __init__(self):
        raise RuntimeError("cannot construct")

    def choose(self, state):
        return state.candidates[0]
