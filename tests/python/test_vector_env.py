"""VectorEnv equals n single environments stepped one by one, autoreset included; bad input."""
import numpy as np
import pytest

import rummage
from conftest import MUJOCO, SHELF


def first_allowed(mask):
    return int(np.flatnonzero(mask)[0])


@pytest.mark.parametrize("task,steps", [(SHELF, 30), (MUJOCO, 3)], ids=["shelf", "mujoco"])
def test_a_vector_env_equals_single_envs_stepped_one_by_one(task, steps):
    n = 2
    vec = rummage.VectorEnv(task, n)
    singles = [rummage.make(task) for _ in range(n)]
    obs, infos = vec.reset(seed=4)
    trials = [4 + i for i in range(n)]
    single = [env.reset(seed=t) for env, t in zip(singles, trials)]
    episodes = 0
    for _ in range(steps):
        for i in range(n):
            for key in obs:
                np.testing.assert_array_equal(obs[key][i], single[i][0][key], err_msg=key)
            np.testing.assert_array_equal(infos["action_mask"][i], single[i][1]["action_mask"])
            assert infos["trial"][i] == single[i][1]["trial"]
        actions = np.array([first_allowed(infos["action_mask"][i]) for i in range(n)])
        obs, rewards, terminated, truncated, infos = vec.step(actions)
        for i in range(n):
            o, r, term, trunc, info = singles[i].step(int(actions[i]))
            assert (rewards[i], terminated[i], truncated[i]) == (r, term, trunc)
            if term or trunc:
                episodes += 1
                assert infos["_final_obs"][i] and infos["final_info"][i]["status"] == info["status"]
                for key in o:
                    np.testing.assert_array_equal(infos["final_obs"][i][key], o[key], err_msg=key)
                trials[i] += n  # the vector env moves n trials on
                single[i] = singles[i].reset(seed=trials[i])
            else:
                assert not infos.get("_final_obs", np.zeros(n, bool))[i]
                single[i] = (o, info)
    if task == SHELF:
        assert episodes >= 2  # autoreset was exercised
    vec.close()
    for env in singles:
        env.close()


def test_spaces_are_batched():
    vec = rummage.VectorEnv(SHELF, 3)
    obs, infos = vec.reset()
    assert vec.observation_space.contains(obs)
    assert infos["action_mask"].shape == (3, vec.single_action_space.n)
    assert list(infos["trial"]) == [0, 1, 2]
    vec.close()


def test_bad_vector_input():
    with pytest.raises(rummage.InputError, match="n must be in"):
        rummage.VectorEnv(SHELF, 0)
    with pytest.raises(TypeError):
        rummage.VectorEnv(SHELF, "2")
    vec = rummage.VectorEnv(SHELF, 2)
    vec.reset()
    with pytest.raises(ValueError, match="expected 2 integer actions"):
        vec.step([1])
    with pytest.raises(ValueError, match="expected 2 integer actions"):
        vec.step([1.5, 2.0])
    with pytest.raises(ValueError, match="outside the action space"):
        vec.step([0, 10**6])
    vec.close()
    with pytest.raises(RuntimeError, match="closed"):
        vec.reset()
