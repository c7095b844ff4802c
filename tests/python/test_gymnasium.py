"""The Gymnasium adapter: registration and Gymnasium's own environment checker. Gymnasium is not a Debian 12
package, so these run where it can be imported (a source checkout on PYTHONPATH) and are skipped elsewhere."""
import warnings

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium", reason="gymnasium is not installed (not a Debian 12 package)")

import rummage  # noqa: E402
import rummage.gym  # noqa: E402,F401
from conftest import MUJOCO, SHELF  # noqa: E402


def test_every_task_id_is_registered():
    for task_id in rummage.registry():
        assert task_id in gymnasium.registry


@pytest.mark.parametrize("task,kwargs", [(SHELF, {}), (MUJOCO, {}),
                                         (MUJOCO, {"render_mode": "rgb_array", "images": True})],
                         ids=["shelf", "mujoco", "mujoco-images"])
def test_the_environment_checker_passes_without_warnings(task, kwargs):
    from gymnasium.utils.env_checker import check_env

    env = gymnasium.make(task, trial=0, **kwargs)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped)
    assert [str(w.message) for w in caught] == []
    env.close()


def test_gymnasium_make_steps_like_rummage_make():
    env = gymnasium.make(SHELF, trial=2)
    obs, info = env.reset(seed=3)
    direct = rummage.make(SHELF, trial=2)
    obs2, info2 = direct.reset(seed=3)
    for key in obs:
        np.testing.assert_array_equal(obs[key], obs2[key])
    assert isinstance(env.observation_space, gymnasium.spaces.Dict)
    assert env.observation_space.contains(obs)
    a = int(np.flatnonzero(info["action_mask"])[0])
    assert env.step(a)[1] == direct.step(a)[1]
    env.close()
    direct.close()
