#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine (as root), builds Rummage and runs every test with ctest, then the fast tests
# again under AddressSanitizer + UndefinedBehaviorSanitizer (clang-16, the asan preset) and every libFuzzer harness
# for 20 s (scripts/fuzz.sh).
# Usage: bash scripts/test.sh [ctest arguments for the default build...]
#        RUMMAGE_SKIP_SANITIZERS=1 bash scripts/test.sh   skips the sanitizer and fuzzing stage
set -euo pipefail
cd "$(dirname "$0")/.."
# Each stage's time, for keeping CI within its limit (the README's numbers come from these lines).
stage_start=$SECONDS
stage() { echo "test.sh: $1 took $((SECONDS - stage_start)) s" >&2; stage_start=$SECONDS; }
bash scripts/install-deps.sh
stage "installing"
# No #include goes up a layer (docs/architecture.md): seconds, before minutes of building.
/usr/bin/python3 scripts/check_layers.py
# ccache may reuse objects compiled in another clone of the repository (paths relative to the clone).
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
cmake --preset default
cmake --build --preset default -j "$(nproc)"
stage "building"
ctest --preset default -j "$(nproc)" "$@"
stage "the tests"
# Throughput: fails only on a 2x, significant slowdown of the posterior chain against the same run's reference
# benchmark (scripts/bench_track.py; README, "Tracking throughput").
/usr/bin/python3 scripts/bench_track.py ci
stage "the throughput check"
[ "${RUMMAGE_SKIP_SANITIZERS:-0}" = 1 ] && exit 0

start=$SECONDS
cmake --preset asan
cmake --build --preset asan -j "$(nproc)"
stage "building with the sanitizers"
source scripts/sanitizer-env.sh
# The fast tests: all but those in tests/asan_excluded.txt (the paper and MuJoCo suite runs, the installed-package
# plugin build and Python module, the rendered oracle's suite run, the packing brute-force property test, the real Slurm cluster, the one-pass =
# two-pass and reused = new world comparisons, the sparse tier's 2000 trials and the arm's every-failure-kind test
# (256 s of a 300 s limit under ASan), which the default build covers and which take minutes under the sanitizers:
# the property test alone ran into ctest's 300 s limit on a fresh machine), and the test that runs every OMPL
# planner (one of OMPL 1.5.2's planners leaks 2000 small allocations inside libompl; RRTConnect, which Rummage uses,
# is leak-checked by the other planner tests).
excluded=$(paste -sd "|" tests/asan_excluded.txt)
# Every test that renders (its name says so: MuJoCo views, video recorders, commands that film or render), or
# builds MuJoCo worlds, which make their renderers (the arm's tests).
rendering="MujocoRenderTest|MujocoWorldTest|MujocoCliTest|RecorderTest|VideoCliTest|VideoCliErrorTest|EpisodeCommandTest|HardeningTest.RenderJson|ArmRemovalTest|ArmExecutionTest|RingLayoutTest|Pr2DemoTest|BeliefAuditTest|RemovalCamerasTest|RenderedOracleTest"
# The Python tests (python.*): the module under python3, with clang's shared runtime preloaded (python/CMakeLists.txt).
python_tests='^python\.'
ctest --preset asan -j "$(nproc)" -E "$excluded|$rendering|$python_tests"
# llvmpipe's JIT-compiled shaders allocate from code LeakSanitizer cannot name (no module to suppress), so the
# rendering tests run with every AddressSanitizer check but leak detection; so do the Python tests, because CPython
# keeps its own objects alive at exit by design, in every stack below the interpreter's frames. They run after the
# rendering tests, not beside them: they use both cores themselves (threads, child processes).
ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" ctest --preset asan -j "$(nproc)" -R "$rendering" -E "$excluded"
ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" ctest --preset asan -j "$(nproc)" -R "$python_tests" -E "$excluded"
stage "the tests under the sanitizers"
bash scripts/fuzz.sh 20 build/asan
stage "fuzzing"
echo "sanitizers and fuzzing: $((SECONDS - start)) s"
