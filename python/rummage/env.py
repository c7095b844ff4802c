"""rummage.make and the environment, with Gymnasium's reset/step conventions (the work is in C++: TrialEnv)."""
import numpy as np

from . import _rummage
from .spaces import Discrete, observation_space


def checked_seed(seed):
    """reset()'s seed as the C++ side takes it: None, or a non-negative int (ValueError otherwise)."""
    if seed is None:
        return None
    if not isinstance(seed, (int, np.integer)) or isinstance(seed, bool) or seed < 0:
        raise ValueError(f"reset(seed=...): seed must be a non-negative int or None, not {seed!r}")
    return int(seed)


class Env:
    """One suite's trials, stepped by an agent.

    Actions are indices: [0, max_objects) take object a out, [max_objects, max_objects + containers) look into
    container a - max_objects. info["action_mask"] says which the world would accept now. Reward is minus the
    step's cost; terminated: the episode ended (info["status"] says how: "found" normally); truncated: the removal
    budget ran out. A refused action is a step with reward 0 and info["refusal"].
    """

    # render() draws one picture per step (a look or a removal); 2 a second shows each step for half a second.
    metadata = {"render_modes": ["rgb_array"], "render_fps": 2}

    def __init__(self, id, trial=None, render_mode=None, images=False, posterior_samples=300):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode={render_mode!r}: the only render mode is 'rgb_array' (MuJoCo worlds)")
        if not isinstance(images, bool):
            raise TypeError(f"images must be a bool, not {type(images).__name__}")
        if trial is not None and (not isinstance(trial, (int, np.integer)) or isinstance(trial, bool)):
            raise TypeError(f"trial must be an int or None, not {type(trial).__name__}")
        if not isinstance(id, str):
            raise TypeError(f"id must be a task id or suite path (str), not {type(id).__name__}")
        if not isinstance(posterior_samples, int) or isinstance(posterior_samples, bool):
            raise TypeError(f"posterior_samples must be an int, not {type(posterior_samples).__name__}")
        self._env = _rummage.TrialEnv(id, None if trial is None else int(trial), images, posterior_samples)
        shape = self._env.image_shape
        if render_mode is not None and shape is None:
            raise ValueError(f"render_mode='rgb_array': the {self._env.world_name} world renders nothing "
                             "(a MuJoCo task does, e.g. rummage/mujoco-paper-v1)")
        self.metadata = {"render_modes": [] if shape is None else ["rgb_array"], "render_fps": 2}
        self.render_mode = render_mode
        self.task_id = self._env.task_id
        e = self._env
        self.action_space = Discrete(e.num_actions)
        self.observation_space = observation_space(e.num_containers, e.max_objects, e.grid_shape, e.num_types,
                                                   e.max_extent, shape if images else None)

    def reset(self, *, seed=None, options=None):
        """(obs, info). seed: with a fixed trial, varies only what is random inside it; without, picks trial
        seed % num_trials (reset() without a seed goes to the next trial in order)."""
        seed = checked_seed(seed)
        if options is not None and not isinstance(options, dict):
            raise TypeError(f"reset(options=...): options must be a dict or None, not {type(options).__name__}")
        return self._env.reset(seed, options)

    def step(self, action):
        """(obs, reward, terminated, truncated, info)."""
        if isinstance(action, (bool, np.bool_)):
            raise TypeError("step(action): action must be an integer index, not bool")
        if isinstance(action, np.ndarray) and action.shape == ():
            action = action.item()
        return self._env.step(action)

    def action_mask(self):
        return self._env.action_mask()

    def action_index(self, action):
        """The index of a rummage.Action (a policy's decision) in the action space."""
        return self._env.action_index(action)

    @property
    def context(self):
        """The episode's SearchContext, for policies (rummage.make_policy) that drive the environment."""
        return self._env.context

    @property
    def unwrapped(self):
        return self

    def render(self):
        """A colour picture of the last look, (height, width, 3) uint8 (render_mode "rgb_array"; MuJoCo worlds)."""
        if self.render_mode is None:
            return None  # Gymnasium's convention: no render mode, nothing rendered
        return self._env.render()

    def close(self):
        self._env.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def make(id, trial=None, render_mode=None, images=False, posterior_samples=300):
    """An environment for the suite with this task id (rummage.registry()) or file: one trial (trial=index of
    rummage.eval_set(id)) or all of them in turn. images=True (MuJoCo worlds) adds the last look's "rgb", "depth"
    and "segmentation" to every observation; render_mode="rgb_array" makes render() return a picture.

    The observation's p_target is Algorithm 1's estimate of each container, drawn with the episode's generator (the
    one env.context.rng gives policies) as Sim+Geom draws it when it chooses, with posterior_samples samples: a C++
    policy driving the environment reads those estimates and makes the decisions it makes in a suite when it uses
    the same samples (sim-geom and the other built-ins take "samples", 300 by default); one that asks for other
    draws (info-gain's packed configurations) draws them after, and its episodes can differ from the suite's.
    After reset, info["status"] is "running" unless the first looks already ended the episode (a noisy detector's
    false report, a diverged simulation): then step raises, and reset again."""
    return Env(id, trial=trial, render_mode=render_mode, images=images, posterior_samples=posterior_samples)
