"""Largest unseen arc of the table first: a policy that needs no expected gains.

From the candidate views, take the one whose base angle is farthest from every base angle
observed so far (the middle of the widest arc of the ring not yet looked from); among equally
far ones, the cheaper move, then the lower torso. It stops when every remaining view is within
`min_gap_rad` of one already seen.

    vantage campaign --seeds 0..9 --policies greedy,py:examples/policies/unseen_arc.py:UnseenArc
"""

import math


def angle_between(a, b):
    """The absolute difference of two angles, wrapped to [0, pi]."""
    d = math.fmod(abs(a - b), 2.0 * math.pi)
    return 2.0 * math.pi - d if d > math.pi else d


class UnseenArc:
    name = "unseen_arc"
    needs_gains = False
    min_gap_rad = 1e-6

    def choose(self, state):
        seen = [v.base_angle_rad for v in state.visited]
        best, best_key = None, None
        for k, view in enumerate(state.candidates):
            gap = min(angle_between(view.base_angle_rad, a) for a in seen)
            # Widest gap first, then the cheaper move, then the lower torso.
            key = (-round(gap, 9), state.costs[k], view.torso_m)
            if best_key is None or key < best_key:
                best, best_key = view, key
        if best is None or -best_key[0] <= self.min_gap_rad:
            return state.give_up("every remaining view looks from an angle already seen")
        return best
