"""reset(seed) twice gives identical observations, also after steps, in every world (as Gymnasium's environment
checker's check_reset_seed and data-equivalence checks do)."""
import numpy as np
import pytest

import rummage
from conftest import MUJOCO, SHELF


def rollout(env, seed, steps):
    """Observations and rewards of a fixed action rule: the lowest allowed removal, else the first look."""
    obs, info = env.reset(seed=seed)
    out = [(obs, 0.0, info["status"])]
    for _ in range(steps):
        mask = info["action_mask"]
        if not mask.any():
            break
        obs, reward, terminated, truncated, info = env.step(int(np.flatnonzero(mask)[0]))
        out.append((obs, reward, info["status"]))
        if terminated or truncated:
            break
    return out


def assert_same(a, b):
    assert len(a) == len(b)
    for (oa, ra, sa), (ob, rb, sb) in zip(a, b):
        assert ra == rb and sa == sb
        for key in oa:
            np.testing.assert_array_equal(oa[key], ob[key], err_msg=key)


@pytest.mark.parametrize("task,steps", [(SHELF, 6), (MUJOCO, 2)], ids=["shelf", "mujoco"])
def test_reset_with_a_seed_is_repeatable(task, steps):
    env = rummage.make(task, trial=1)
    first = rollout(env, 7, steps)
    second = rollout(env, 7, steps)
    assert_same(first, second)
    other = rummage.make(task, trial=1)  # a fresh environment too
    assert_same(first, rollout(other, 7, steps))
    env.close()
    other.close()


def test_without_a_fixed_trial_the_seed_picks_the_trial():
    env = rummage.make(SHELF)
    n = env._env.num_trials
    _, a = env.reset(seed=5)
    _, b = env.reset(seed=5 + n)
    assert a["trial"] == b["trial"] == 5
    _, c = env.reset()
    assert c["trial"] == 6  # reset() without a seed: the next trial in order
    _, d = env.reset(seed=3)
    assert (d["domain"], d["target"]) == (1, "pot")  # domain-major: trial 3 is domain 1's second target


def test_the_eval_set_is_frozen_and_names_every_trial():
    trials = rummage.eval_set(SHELF)
    assert len(trials) == 240 and trials[0]["index"] == 0
    assert [t["target"] for t in trials[:2]] == ["cup", "pot"]
    assert rummage.eval_set(SHELF) == trials  # the same every time
    assert len({t["seed"] for t in trials}) == len(trials)
