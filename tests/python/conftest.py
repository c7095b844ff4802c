"""Shared fixtures. ctest runs these with PYTHONPATH holding the built module and python/examples, and
RUMMAGE_BIN naming the rummage program of the same build."""
import os

import pytest

# Under the asan preset, ctest preloads clang's shared AddressSanitizer runtime into python3 (python/CMakeLists.txt).
# The rummage program links its own copy and refuses to start beside a second, so the preload is taken out of the
# environment the tests' programs inherit, and given back only to child interpreters (python_child_env).
SANITIZER_PRELOAD = os.environ.pop("LD_PRELOAD", None)


def python_child_env():
    """The environment for a child python3 that imports rummage: this one's, with the sanitizer preload if any."""
    env = dict(os.environ)
    if SANITIZER_PRELOAD:
        env["LD_PRELOAD"] = SANITIZER_PRELOAD
    return env


SHELF = "rummage/paper-fig4-ci-v1"
MUJOCO = "rummage/mujoco-paper-v1"


@pytest.fixture
def rummage_bin():
    path = os.environ.get("RUMMAGE_BIN")
    if not path:
        pytest.skip("RUMMAGE_BIN is not set (ctest sets it)")
    return path


def run_with_policy(env, policy_name="sim-geom", on_decision=None):
    """Steps a reset environment to its episode's end with a registered policy; returns (terminated, last info).
    on_decision(decision), if given, sees each decision before it is stepped."""
    import rummage

    policy = rummage.make_policy(policy_name)
    policy.reset(env.context)
    while True:
        decision = policy.choose(env.context)
        if on_decision is not None:
            on_decision(decision)
        _, _, terminated, truncated, info = env.step(env.action_index(decision.action))
        if terminated or truncated:
            return terminated, info
