"""Rummage from Python: search for occluded objects with the model of Wong, Kaelbling and Lozano-Perez (2013).

    import rummage
    env = rummage.make("rummage/paper-fig4-v1", trial=0)
    obs, info = env.reset()
    obs, reward, terminated, truncated, info = env.step(action)

The C++ core does the work (_rummage); this package gives it Gymnasium's conventions and Python policies.
"""
from ._rummage import (  # noqa: F401
    Action,
    Box3,
    ContainerBelief,
    ContentsEstimate,
    CppPolicy,
    Decision,
    InputError,
    RecorderOptions,
    Rng,
    SearchBelief,
    SearchContext,
    SeenObject,
    __version__,
    eval_set,
    load_plugin,
    make_policy,
    policies,
    registry,
    suite_info,
    suite_path,
)
from .env import Env, make  # noqa: F401
from .vector import VectorEnv  # noqa: F401
from .video import record  # noqa: F401
from .policy import Param, Policy, register_policy  # noqa: F401
from .spaces import Box, Dict, Discrete  # noqa: F401
from . import bench  # noqa: F401
