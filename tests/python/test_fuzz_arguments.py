"""Random arguments into every bound function and method: each call returns or raises a Python exception, never
crashes the interpreter. Runs in a child interpreter per seed, so a crash is a failed test with its seed, not a dead
pytest. (Calls that run whole suites or write videos are left out: bench.run and record are tested with bad input
elsewhere.) In the asan preset's build (scripts/test.sh) the same calls run under AddressSanitizer and UBSan, so a
read past a buffer or a use after free in the binding fails the test even where it would not crash."""
import subprocess
import sys

import pytest

from conftest import SANITIZER_PRELOAD, python_child_env

FUZZ = r'''
import math, random, sys
import numpy as np
import rummage
from rummage import _rummage as R

seed, calls = int(sys.argv[1]), int(sys.argv[2])
rng = random.Random(seed)
values = [0, 1, 2, 3, -1, 7, 609, 610, 10**6, 2**31, -2**31 - 1, 2**63, -2**63, 2**64 + 1, 10**40, 0.5, -2.5,
          math.nan, math.inf, -math.inf, True, False, None, "", "x" * 300, "rummage/paper-fig4-ci-v1",
          "rummage/nope-v1", "rummage/paper-fig4-v0", "/nonexistent/file.json", "\0", b"bytes", [], [0], [1, 2, 3],
          [-1] * 4, ["a"], (1,), {}, {"k": 1}, {"samples": 5}, {"samples": 10**9}, np.int64(2), np.int32(-1),
          np.float64(1.5), np.array([1, 2]), np.zeros((2, 2)), np.array(3), object(), rummage.Action.look(0),
          rummage.Action.remove(-5), rummage.Action.remove(10**9), rummage.Decision.look(0), rummage.Rng(1)]

env = rummage.make("rummage/paper-fig4-ci-v1", trial=0)
env.reset()
ctx = env.context
belief = ctx.belief
container = belief.container(0)
policy = rummage.make_policy("sim-geom")
vector = rummage.VectorEnv("rummage/paper-fig4-ci-v1", 2)
vector.reset()

skip = {"_run_suite", "_record_trial", "_cpp_episodes", "_report"}  # whole runs; tested with bad input elsewhere

def callables():
    out = []
    for obj in (R, env, env._env, ctx, belief, container, policy, vector, vector._envs, rummage.Rng(5),
                rummage.Action, rummage.Decision, rummage.spaces):
        for name in dir(obj):
            if name.startswith("__") or name in skip:
                continue
            attr = getattr(obj, name, None)
            if callable(attr) and not isinstance(attr, type):
                out.append((f"{type(obj).__name__}.{name}", attr))
    out += [("make", rummage.make), ("VectorEnv", rummage.VectorEnv), ("Rng", rummage.Rng),
            ("register_policy", rummage.register_policy), ("eval_set", rummage.eval_set)]
    return out

targets = callables()
for i in range(calls):
    name, f = rng.choice(targets)
    args = [rng.choice(values) for _ in range(rng.randint(0, 3))]
    try:
        result = f(*args)
        if isinstance(result, (rummage.Env, rummage.VectorEnv)):
            result.close()
    except Exception:
        pass
    # Whatever was called, the environment still works (or says it is closed).
    if i % 50 == 0:
        try:
            env.reset()
            ctx, belief = env.context, env.context.belief
            container = belief.container(0)
        except RuntimeError:
            pass
with open("/proc/self/maps") as maps:
    under_asan = "libclang_rt.asan" in maps.read()
print("survived", len(targets), "callables", "under AddressSanitizer" if under_asan else "without a sanitizer")
'''


@pytest.mark.parametrize("seed", range(8))
def test_random_arguments_raise_python_exceptions_never_crash(seed, tmp_path):
    done = subprocess.run([sys.executable, "-c", FUZZ, str(seed), "400"], capture_output=True, text=True,
                          cwd=tmp_path, timeout=600, env=python_child_env())
    assert done.returncode == 0, f"seed {seed}: exit {done.returncode}\n{done.stderr[-3000:]}"
    assert "survived" in done.stdout
    # Under the asan preset the calls ran with AddressSanitizer and UBSan watching, not merely beside them.
    expected = "under AddressSanitizer" if SANITIZER_PRELOAD else "without a sanitizer"
    assert expected in done.stdout, done.stdout
