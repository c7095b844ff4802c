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


def observation_space(containers, max_objects, grid, types, extent, image_shape=None):
    """The observation of an environment with these sizes (see rummage.Env): what the searcher knows, exactly;
    with image_shape (height, width), the last look's images too."""
    m, c = max_objects, containers
    images = {}
    if image_shape is not None:
        h, w = image_shape
        images = {"rgb": Box(0, 255, (h, w, 3), np.uint8),
                  "depth": Box(0.0, 1.0e4, (h, w), np.float32),  # metres along the optical axis (far plane: nothing)
                  "segmentation": Box(-1, 2**31 - 1, (h, w), np.int32)}  # MuJoCo geom id, -1 background
    return Dict({
        "p_target": Box(0.0, 1.0, (c,), np.float64),
        "object_seen": Box(0, 1, (m,), np.bool_),
        "object_removed": Box(0, 1, (m,), np.bool_),
        "object_type": Box(-1, types - 1, (m,), np.int32),
        "object_container": Box(-1, c - 1, (m,), np.int32),
        # Boxes in the container's frame: within its interior, give or take what a settled pose adds (metres).
        "object_box": Box(-extent, 2.0 * extent, (m, 6), np.float64),
        "unobserved": Box(0, 1, (c,) + tuple(grid), np.bool_),
        **images,
    })
