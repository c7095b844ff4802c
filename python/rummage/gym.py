"""Gymnasium adapter: `import rummage.gym` registers every task id in Gymnasium's registry, so
gymnasium.make("rummage/paper-fig4-v1") works. Gymnasium is not a Debian 12 package: the core module never needs
it, and this module raises ImportError without it.

Its environments are gymnasium.Env subclasses with gymnasium.spaces; the work is rummage.Env's.
"""
import gymnasium
import numpy as np
from gymnasium import spaces

import rummage
from . import spaces as rummage_spaces


def to_gymnasium(space):
    """A rummage space as the gymnasium space it describes."""
    if isinstance(space, rummage_spaces.Discrete):
        return spaces.Discrete(space.n)
    if isinstance(space, rummage_spaces.Box):
        return spaces.Box(low=space.low, high=space.high, shape=space.shape, dtype=space.dtype)
    if isinstance(space, rummage_spaces.Dict):
        return spaces.Dict({key: to_gymnasium(s) for key, s in space.spaces.items()})
    raise TypeError(f"no gymnasium space for {space!r}")


class RummageEnv(gymnasium.Env):
    """A Rummage task as a Gymnasium environment (see rummage.Env for actions, rewards and observations)."""

    # render() draws one picture per step (a look or a removal); 2 a second shows each step for half a second.
    metadata = {"render_modes": ["rgb_array"], "render_fps": 2}  # MuJoCo tasks; an instance of a shelf task says []

    def __init__(self, task_id, trial=None, render_mode=None, images=False):
        self._env = rummage.make(task_id, trial=trial, render_mode=render_mode, images=images)
        self.metadata = dict(self._env.metadata)
        self.render_mode = render_mode
        self.action_space = to_gymnasium(self._env.action_space)
        self.observation_space = to_gymnasium(self._env.observation_space)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        return self._env.reset(seed=seed, options=options)

    def step(self, action):
        return self._env.step(action)

    def render(self):
        return self._env.render()

    def action_masks(self):
        """Which actions the world would accept now (the masked-action convention)."""
        return self._env.action_mask()

    def close(self):
        self._env.close()


def register_all():
    """Registers every shipped task id with Gymnasium (idempotent)."""
    for task_id in rummage.registry():
        if task_id not in gymnasium.registry:
            gymnasium.register(id=task_id, entry_point="rummage.gym:RummageEnv", kwargs={"task_id": task_id},
                               nondeterministic=False)


register_all()
