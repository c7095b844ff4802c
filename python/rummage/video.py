"""Videos from Python, with the recorder `rummage episode` and `bench run --video` use."""
import os

from . import _rummage
from .env import Env


def record(env_or_task, path, trial=None, width=640, height=480, fps=30, crf=23, codec="auto", look_hold_s=0.5,
           end_hold_s=1.0):
    """Films an episode to path (MP4).

    record(env, path): the environment's next episode, from its reset to its end (the file is finished when the
    episode ends; an episode cut short by another reset or close leaves no file). Returns None.
    record(task_id, path, trial=N): trial N of the suite (its index in trials.jsonl, policy included), run exactly
    as bench run runs it. Returns {path, frames, codec, status, removals, policy}.
    """
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"path must be a file path, not {type(path).__name__}")
    options = _rummage.RecorderOptions(width, height, fps, crf, codec, look_hold_s, end_hold_s)
    if isinstance(env_or_task, Env):
        if trial is not None:
            raise ValueError("record(env, ...): trial= is for a task id; the environment's next episode is filmed")
        env_or_task._env.record(os.fspath(path), options)
        return None
    if isinstance(env_or_task, str):
        if trial is None or not isinstance(trial, int) or isinstance(trial, bool):
            raise ValueError("record(task_id, path, trial=N): an int trial index is required")
        return _rummage._record_trial(env_or_task, trial, os.fspath(path), options)
    raise TypeError(f"record needs a rummage.Env or a task id, not {type(env_or_task).__name__}")
