"""Information gain per cost from the belief the state gives: a policy that computes its own gain.

Each hypothesis of the belief says where the target may be. A view tells most about the
hypotheses it sees from a direction not yet looked from: for every candidate view v and every
hypothesis h, the novelty of v for h is (1 - cos a) / 2, where a is the angle at h between the
laser's position at v and the nearest laser position of the views observed so far. The gain of v
is the belief-weighted novelty, sum_h p(h) * novelty(v, h); the policy takes the largest gain per
unit cost of the move, and gives up when no view would add more than `min_gain`.

    vantage campaign --seeds 0..9 --policies greedy,py:examples/policies/belief_gain.py:BeliefGainPerCost
"""

import numpy as np


class BeliefGainPerCost:
    name = "belief_gain"
    needs_gains = False  # it does not ask the C++ loop for the expected utility gains
    min_gain = 1e-3
    min_probability = 1e-4  # hypotheses below this normalised probability are left out

    def choose(self, state):
        belief = [h for h in state.belief if h.p_normalised >= self.min_probability]
        if not belief:
            return state.give_up("the belief holds no hypothesis")
        p = np.array([h.p_normalised for h in belief])
        p /= p.sum()
        target_xy = np.array([[h.x_m, h.y_m] for h in belief])  # H x 2

        def directions(view):
            """Unit vectors from each hypothesis to the laser at `view` (H x 2)."""
            d = np.asarray(state.sensor_origin(view)[:2]) - target_xy
            return d / np.linalg.norm(d, axis=1, keepdims=True)

        seen = np.stack([directions(v) for v in state.visited])  # V x H x 2
        best, best_ratio = None, None
        for k, view in enumerate(state.candidates):
            d = directions(view)  # H x 2
            cos_nearest = np.max(np.einsum("vhc,hc->vh", seen, d), axis=0)  # H
            gain = float(np.dot(p, (1.0 - np.clip(cos_nearest, -1.0, 1.0)) / 2.0))
            if gain <= self.min_gain:
                continue
            ratio = gain / state.costs[k]
            if best_ratio is None or ratio > best_ratio:
                best, best_ratio = view, ratio
        if best is None:
            return state.give_up("no view sees the belief from a new direction")
        return best
