"""A new policy in a few lines: search where the most unobserved room is left that could hold the target,
weighted by the model's belief; take out the object with the lowest action cost there."""
import rummage


class FullestFirst(rummage.Policy):
    """P(target in c) times hidden objects expected in c, cheapest removal first."""

    name = "fullest-first"
    params = [rummage.Param("weight", "float", 1.0, 0.0, 10.0, "exponent on the expected hidden objects")]

    def __init__(self, weight):
        self.weight = weight

    def choose(self, ctx):
        best, best_score = None, -1.0
        for c in range(ctx.num_containers):
            removable = ctx.removable_objects(c)
            if not removable:
                continue
            estimate = ctx.belief.container(c).estimate(ctx.rng)
            score = estimate.p_in[ctx.target_type] * (1.0 + estimate.expected_hidden) ** self.weight
            if score > best_score:
                best, best_score = c, score
        if best is None:
            return rummage.Decision.give_up("nothing left to take out")
        cheapest = min(ctx.removable_objects(best), key=lambda o: ctx.action_cost(rummage.Action.remove(o)))
        return rummage.Decision.remove(cheapest)
