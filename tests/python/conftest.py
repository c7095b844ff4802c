"""Shared fixtures. ctest runs these with PYTHONPATH holding the built module and python/examples, and
RUMMAGE_BIN naming the rummage program of the same build."""
import os

import pytest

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
