#!/usr/bin/env bash
# Installs this build into a scratch prefix and uses the module from there alone: python3 finds it under the
# prefix's package folder, it loads the installed libraries through its RUNPATH (no LD_LIBRARY_PATH), and it reads
# the installed suites and models, not the source tree's.
# Usage: installed_module_test.sh BUILD_DIR PYTHON PYTHON_DIR (PYTHON_DIR relative to the prefix)
set -euo pipefail
trap 'echo "installed_module_test: line $LINENO failed (exit $?)" >&2' ERR
build_dir=$1
python=$2
python_dir=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
[ -f "$work/prefix/$python_dir/rummage/__init__.py" ] || { echo "FAIL: no rummage package under $python_dir" >&2; exit 1; }
cd "$work"
env -u LD_LIBRARY_PATH -u RUMMAGE_DATA_DIR PYTHONPATH="$work/prefix/$python_dir" PYTHONDONTWRITEBYTECODE=1 \
  "$python" - "$work/prefix" <<'PY'
import sys
prefix = sys.argv[1]
import rummage
assert rummage.__file__.startswith(prefix), rummage.__file__
path = rummage.suite_path("rummage/paper-fig4-ci-v1")
assert path.startswith(prefix + "/share/rummage/benchmark/suites/"), path
env = rummage.make("rummage/paper-fig4-ci-v1", trial=0)
obs, info = env.reset(seed=1)
policy = rummage.make_policy("sim-geom")
policy.reset(env.context)
done = False
while not done:
    _, _, terminated, truncated, info = env.step(env.action_index(policy.choose(env.context).action))
    done = terminated or truncated
assert info["status"] == "found", info
print("installed module: ok,", info["removals"], "removals")
PY
