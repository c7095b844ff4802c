"""rummage.VectorEnv: n environments of one suite stepped at once on C++ threads, with Gymnasium's vector
conventions: batched observations (a first axis of n), rewards/terminated/truncated as arrays, infos as a dict of
arrays with a boolean "_key" mask per key. Autoreset is same-step: when an episode ends, its environment is reset
at once and the step returns the new episode's first observation; the ended one's last observation and info are
in infos["final_obs"] / infos["final_info"] (masked by "_final_obs" / "_final_info"). Environment i starts at
trial i (or seed + i) and moves n trials on after each episode."""
import numpy as np

from . import _rummage
from .env import checked_seed
from .spaces import Box, Dict, Discrete, observation_space


def stack_infos(infos):
    """A list of n info dicts -> one dict of n-arrays, each key with its "_key" mask (Gymnasium's vector infos)."""
    n = len(infos)
    out = {}
    for key in sorted({k for info in infos for k in info}):
        present = np.array([key in info for info in infos])
        values = [info.get(key) for info in infos]
        if key == "action_mask":
            out[key] = np.stack(values)
        elif all(isinstance(v, (bool, np.bool_)) for v in values if v is not None) and present.all():
            out[key] = np.array(values, dtype=bool)
        elif all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values if v is not None) and present.all():
            out[key] = np.array(values)
        else:
            array = np.empty(n, dtype=object)
            array[:] = values
            out[key] = array
        out["_" + key] = present
    return out


class VectorEnv:
    """n environments of the suite with this task id, stepped on C++ threads with the GIL released."""

    def __init__(self, id, n):
        if not isinstance(id, str):
            raise TypeError(f"id must be a task id or suite path (str), not {type(id).__name__}")
        if not isinstance(n, (int, np.integer)) or isinstance(n, bool):
            raise TypeError(f"n must be an int, not {type(n).__name__}")
        self._envs = _rummage.VectorTrialEnv(id, int(n))
        self.num_envs = int(n)
        self.task_id = self._envs.task_id
        e = self._envs
        self.single_action_space = Discrete(e.num_actions)
        self.single_observation_space = observation_space(e.num_containers, e.max_objects, e.grid_shape, e.num_types,
                                                          e.max_extent)
        self.observation_space = Dict({k: Box(s.low, s.high, (self.num_envs,) + s.shape, s.dtype)
                                       for k, s in self.single_observation_space.spaces.items()})
        self.action_space = Box(0, self._envs.num_actions - 1, (self.num_envs,), np.int64)

    def reset(self, *, seed=None, options=None):
        seed = checked_seed(seed)
        if options:
            raise ValueError(f"reset(options=...): unknown options {sorted(options)} (a VectorEnv takes none)")
        obs, infos = self._envs.reset(seed)
        return obs, stack_infos(infos)

    def step(self, actions):
        actions = np.asarray(actions)
        if actions.shape != (self.num_envs,) or not np.issubdtype(actions.dtype, np.integer):
            raise ValueError(f"step(actions): expected {self.num_envs} integer actions, got shape {actions.shape} "
                             f"of {actions.dtype}")
        obs, rewards, terminated, truncated, infos = self._envs.step([int(a) for a in actions])
        return (obs, np.array(rewards, dtype=np.float64), np.array(terminated, dtype=bool),
                np.array(truncated, dtype=bool), stack_infos(infos))

    def close(self):
        self._envs.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
