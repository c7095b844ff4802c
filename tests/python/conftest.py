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
