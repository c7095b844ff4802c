"""MuJoCo worlds: render() returns the last look's picture; images=True adds the look's images to observations."""
import numpy as np
import pytest

import rummage
from conftest import MUJOCO


def test_render_returns_an_rgb_array_of_the_cameras_size():
    env = rummage.make(MUJOCO, trial=0, render_mode="rgb_array")
    env.reset()
    h, w = env._env.image_shape
    picture = env.render()
    assert picture.shape == (h, w, 3) and picture.dtype == np.uint8
    assert picture.std() > 5  # a scene, not a blank buffer
    assert env.metadata["render_modes"] == ["rgb_array"]
    env.close()
    with pytest.raises(RuntimeError, match="closed"):
        env.render()


def test_images_in_observations_are_the_last_looks_and_repeat_by_seed():
    env = rummage.make(MUJOCO, trial=1, images=True)
    obs, info = env.reset(seed=2)
    assert env.observation_space.contains(obs)
    h, w = env._env.image_shape
    assert obs["rgb"].shape == (h, w, 3) and obs["depth"].shape == (h, w) and obs["segmentation"].shape == (h, w)
    assert (obs["segmentation"] >= 0).any() and (obs["segmentation"] == -1).any() or (obs["segmentation"] >= 0).all()
    assert np.isfinite(obs["depth"]).all() and (obs["depth"] > 0).all()
    again, _ = env.reset(seed=2)
    for key in ("rgb", "depth", "segmentation"):
        np.testing.assert_array_equal(obs[key], again[key], err_msg=key)
    look = env._env.max_objects  # a look into container 0 renders that container
    obs2, *_ = env.step(look)
    assert not np.array_equal(obs2["depth"], obs["depth"]) or env._env.num_containers == 1
    env.close()
