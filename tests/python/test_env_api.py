"""The environment's shapes, dtypes, spaces, masks, refusals and bad input."""
import numpy as np
import pytest

import rummage
from conftest import SHELF, run_with_policy


@pytest.fixture
def env():
    e = rummage.make(SHELF, trial=0)
    yield e
    e.close()


def test_registry_lists_every_shipped_suite_by_versioned_id():
    ids = rummage.registry()
    assert SHELF in ids and "rummage/paper-fig4-v1" in ids and "rummage/mujoco-pr2-v1" in ids
    assert ids == sorted(ids)
    for task in ids:
        assert task.startswith("rummage/") and task.rsplit("-v", 1)[1].isdigit()


def test_observation_matches_its_space_exactly(env):
    obs, info = env.reset()
    space = env.observation_space
    assert set(obs) == set(space.spaces)
    for key, box in space.spaces.items():
        assert obs[key].shape == box.shape, key
        assert obs[key].dtype == np.dtype(box.dtype), key
    assert space.contains(obs)
    c, m = env._env.num_containers, env._env.max_objects
    assert obs["p_target"].shape == (c,) and obs["object_box"].shape == (m, 6)
    assert env.action_space.n == m + c
    assert info["action_mask"].shape == (env.action_space.n,) and info["action_mask"].dtype == np.bool_
    assert info["status"] == "running"


def test_the_initial_looks_are_in_the_first_observation(env):
    obs, info = env.reset()
    seen = np.flatnonzero(obs["object_seen"])
    assert len(seen) > 0 and info["looks"] == env._env.num_containers
    assert (obs["object_type"][seen] >= 0).all() and (obs["object_type"][~obs["object_seen"]] == -1).all()
    box = obs["object_box"][seen]
    assert (box[:, 3:] > box[:, :3]).all()
    assert obs["unobserved"].any() and not obs["unobserved"].all()
    assert ((obs["p_target"] >= 0) & (obs["p_target"] <= 1)).all()


def test_the_mask_allows_what_the_world_accepts_and_nothing_unseen(env):
    obs, info = env.reset()
    mask = info["action_mask"]
    m = env._env.max_objects
    assert mask[m:].all()  # every look
    removable = np.flatnonzero(mask[:m])
    assert len(removable) > 0
    assert obs["object_seen"][removable].all() and not obs["object_removed"][removable].any()
    _, reward, terminated, truncated, info = env.step(int(removable[0]))
    assert "refusal" not in info and reward == -1.0 and not truncated
    assert info["removals"] == 1


def test_a_refused_action_costs_nothing_and_says_why(env):
    obs, info = env.reset()
    unseen = int(np.flatnonzero(~obs["object_seen"])[0])
    assert not info["action_mask"][unseen]
    obs2, reward, terminated, truncated, info = env.step(unseen)
    assert reward == 0.0 and not terminated and not truncated
    assert info["refusal"] == "not_seen" and "has not been seen" in info["refusal_text"]
    assert info["refusals"] == 1 and info["removals"] == 0
    for key in obs:
        np.testing.assert_array_equal(obs[key], obs2[key], err_msg=key)


@pytest.mark.parametrize("bad", [-1, 10**9, 610 + 10])
def test_an_action_outside_the_space_raises_value_error(env, bad):
    env.reset()
    with pytest.raises(ValueError, match="outside the action space"):
        env.step(bad)


@pytest.mark.parametrize("bad", ["3", 2.5, None, [1], True])
def test_an_action_of_the_wrong_type_raises_type_error(env, bad):
    env.reset()
    with pytest.raises(TypeError, match="action"):
        env.step(bad)


def test_numpy_integers_are_actions(env):
    obs, info = env.reset()
    first = np.flatnonzero(info["action_mask"])[0]
    env.step(np.int64(first))
    env.step(np.array(env._env.max_objects))


def test_bad_reset_arguments_name_themselves(env):
    with pytest.raises(ValueError, match="seed"):
        env.reset(seed=-1)
    with pytest.raises(ValueError, match="seed"):
        env.reset(seed="1")
    with pytest.raises(ValueError, match="unknown option 'trial_index'"):
        env.reset(options={"trial_index": 3})
    with pytest.raises(TypeError, match="options"):
        env.reset(options=[1])


def test_step_before_reset_and_after_close_raise(env):
    with pytest.raises(RuntimeError, match="reset"):
        env.step(0)
    env.reset()
    env.close()
    with pytest.raises(RuntimeError, match="closed"):
        env.step(0)
    with pytest.raises(RuntimeError, match="closed"):
        env.reset()


def test_stepping_a_finished_episode_asks_for_reset(env):
    env.reset()
    with pytest.raises(ValueError, match="'oracle' needs the ground truth"):
        rummage.make_policy("oracle").reset(env.context)
    terminated, info = run_with_policy(env)
    assert info["status"] == "found" and terminated
    assert not info["action_mask"].any()
    with pytest.raises(RuntimeError, match="episode is over"):
        env.step(0)


def test_bad_make_arguments():
    with pytest.raises(TypeError, match="trial"):
        rummage.make(SHELF, trial="0")
    with pytest.raises(rummage.InputError, match="trial 240 is outside"):
        rummage.make(SHELF, trial=240)
    with pytest.raises(TypeError, match="id"):
        rummage.make(3)
    with pytest.raises(ValueError, match="render_mode"):
        rummage.make(SHELF, render_mode="human")


def test_the_shelf_world_renders_nothing_and_says_so(env):
    env.reset()
    assert env.render() is None  # no render mode: nothing rendered (Gymnasium's convention)
    assert env.metadata["render_modes"] == []
    with pytest.raises(ValueError, match="the shelf world renders nothing"):
        rummage.make(SHELF, render_mode="rgb_array")
    with pytest.raises(ValueError, match="images=True: the shelf world renders no images"):
        rummage.make(SHELF, images=True)
    with pytest.raises(RuntimeError, match="the shelf world renders nothing"):
        env._env.render()


def test_a_stale_context_raises_instead_of_reading_freed_memory():
    env = rummage.make(SHELF, trial=0)
    env.reset()
    ctx = env.context
    belief, rng = ctx.belief, ctx.rng
    container = belief.container(0)
    assert ctx.removable_objects(0) == ctx.removable_objects(0)
    env.reset()  # a new episode: what was read from the last one is stale
    for use in (lambda: ctx.removable_objects(0), lambda: belief.seen, lambda: container.estimate(rng),
                lambda: rng.below(3), lambda: rummage.make_policy("sim-geom").choose(ctx)):
        with pytest.raises(RuntimeError, match="episode that is over or was reset"):
            use()
    fresh = env.context
    env.close()
    with pytest.raises(RuntimeError, match="episode that is over"):
        fresh.belief
    del env
    with pytest.raises(RuntimeError):
        fresh.target_type


def test_a_context_kept_by_a_python_policy_goes_stale_after_its_call(tmp_path):
    kept = []

    class Keeper(rummage.Policy):
        name = "keeper"

        def choose(self, ctx):
            kept.append(ctx)
            for c in range(ctx.num_containers):
                if ctx.removable_objects(c):
                    return rummage.Decision.remove(ctx.removable_objects(c)[0])
            return rummage.Decision.give_up("nothing")

    rummage.bench.run(SHELF, tmp_path, policies=[Keeper], stop_after=1, progress=False)
    assert kept
    with pytest.raises(RuntimeError, match="policy call that returned"):
        kept[0].removable_objects(0)
    assert isinstance(rummage.Rng(3).below(10), int)  # a generator Python made is its own
