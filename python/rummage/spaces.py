"""Exact descriptions of observations and actions, without Gymnasium (rummage.gym turns them into gymnasium.spaces)."""
from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class Discrete:
    """Integers in [0, n)."""

    n: int

    def contains(self, x):
        return isinstance(x, (int, np.integer)) and 0 <= int(x) < self.n


@dataclass(frozen=True)
class Box:
    """An array of a shape and dtype whose entries lie in [low, high]."""

    low: float
    high: float
    shape: tuple
    dtype: type

    def contains(self, x):
        return (isinstance(x, np.ndarray) and x.shape == self.shape and x.dtype == np.dtype(self.dtype)
                and (x.size == 0 or (x.min() >= self.low and x.max() <= self.high)))


@dataclass(frozen=True)
class Dict:
    """Named spaces: an observation is a dict with exactly these keys."""

    spaces: dict = field(default_factory=dict)

    def contains(self, x):
        return (isinstance(x, dict) and set(x) == set(self.spaces)
                and all(space.contains(x[key]) for key, space in self.spaces.items()))


def observation_space(containers, max_objects, grid, types, extent):
    """The observation of an environment with these sizes (see rummage.Env): what the searcher knows, exactly."""
    m, c = max_objects, containers
    return Dict({
        "p_target": Box(0.0, 1.0, (c,), np.float64),
        "object_seen": Box(0, 1, (m,), np.bool_),
        "object_removed": Box(0, 1, (m,), np.bool_),
        "object_type": Box(-1, types - 1, (m,), np.int32),
        "object_container": Box(-1, c - 1, (m,), np.int32),
        # Boxes in the container's frame: within its interior, give or take what a settled pose adds (metres).
        "object_box": Box(-extent, 2.0 * extent, (m, 6), np.float64),
        "unobserved": Box(0, 1, (c,) + tuple(grid), np.bool_),
    })
