"""Sim+Geom (paper Sec. IV) written in Python on the bound belief: greedy on Algorithm 1's P(target in c), taking
out the chosen container's largest front object. Its suite records equal the C++ sim-geom's, record for record
apart from timing (python/tests/test_policies.py), so it is a template for porting policies both ways."""
import rummage


def argmax_with_random_ties(scores, rng):
    """Index of the highest score; ties (within 1e-12) broken uniformly with the trial's generator."""
    best, ties = -1, 0
    for i, s in enumerate(scores):
        if best < 0 or s > scores[best] + 1e-12:
            best, ties = i, 1
        elif abs(s - scores[best]) <= 1e-12:
            ties += 1  # reservoir choice: each tie is kept with probability 1 / (ties seen)
            if rng.below(ties) == 0:
                best = i
    return best


def largest_front_object(ctx, container):
    """The removable object whose front face (width x height) is largest; ties go to the lower id."""
    best, best_area = -1, -1.0
    for obj in ctx.removable_objects(container):
        seen = ctx.belief.find(obj)
        area = (seen.box.max[0] - seen.box.min[0]) * (seen.box.max[2] - seen.box.min[2])
        if area > best_area + 1e-12 or (abs(area - best_area) <= 1e-12 and obj < best):
            best, best_area = obj, area
    return best


class SimGeom(rummage.Policy):
    """Sim+Geom in Python: greedy on Algorithm 1's P(target in c)."""

    name = "py-sim-geom"

    def choose(self, ctx):
        n, target, belief = ctx.num_containers, ctx.target_type, ctx.belief
        p = [belief.container(c).estimate(ctx.rng).p_in[target] for c in range(n)]
        candidates = [c for c in range(n) if ctx.removable_objects(c)]
        if not candidates:
            return rummage.Decision.give_up("no container has an object that can be taken out", p)
        scores = [p[c] for c in candidates]
        chosen = argmax_with_random_ties(scores, ctx.rng)
        if scores[chosen] <= 0.0:
            # The model says no unobserved space can hold the target: fall back to type similarity, not stall.
            theta = [belief.container(c).posterior_mean(ctx.rng)[target] for c in range(n)]
            chosen = argmax_with_random_ties([theta[c] for c in candidates], ctx.rng)
        return rummage.Decision.remove(largest_front_object(ctx, candidates[chosen]), p)
