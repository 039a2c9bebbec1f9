"""The paper's adaptive greedy written in Python: argmax of Δ_f / cost over the candidates with
Δ_f > 1e-9 (the decision parameters' min_gain), the first on ties, as planner's greedy does."""


class PyGreedy:
    name = "py_greedy"
    needs_gains = True

    def choose(self, state):
        best, best_ratio = None, 0.0
        for view, gain, cost in zip(state.candidates, state.gains, state.costs):
            if not gain > 1e-9 or not cost > 0.0:
                continue
            ratio = gain / cost
            if best is None or ratio > best_ratio:
                best, best_ratio = view, ratio
        if best is None:
            return state.give_up("no action has a positive expected gain")
        return best
