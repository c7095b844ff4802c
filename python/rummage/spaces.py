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
