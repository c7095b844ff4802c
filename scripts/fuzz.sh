#!/usr/bin/env bash
# Runs every libFuzzer harness (tests/fuzz/) for a fixed time each, from seed corpora made of the shipped files
# (models/, benchmark/suites/) and of a small run's outputs; fails on the first crash, hang, leak or UB report.
# Usage: bash scripts/fuzz.sh [SECONDS per harness, default 20] [BUILD dir of the asan preset, default build/asan]
# The corpora grow under BUILD/fuzz-corpus/ and are reused by later runs; see docs/fuzzing.md for long runs.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
build=${2:-build/asan}
bin=$build/bin
[ -x "$bin/catalog_fuzzer" ] || { echo "fuzz: no harnesses in $bin (cmake --preset asan && cmake --build --preset asan)" >&2; exit 2; }
source scripts/sanitizer-env.sh
seeds=$build/fuzz-seeds
rm -rf "$seeds"
mkdir -p "$seeds"
seed() {  # seed HARNESS FILE...
  local harness=$1
  shift
  mkdir -p "$seeds/$harness"
  cp "$@" "$seeds/$harness/"
}
seed catalog models/objects/catalog.json
seed training models/training/*.json
seed container models/containers/*.json tests/fuzz/regressions/container-*.json
seed suite benchmark/suites/*.json
seed urdf models/robots/pr2/pr2.urdf tests/fuzz/regressions/urdf-*.urdf
seed object_asset models/objects/mjcf/*.xml
seed demo models/demos/pr2-search/demo.json
# The suites' "mujoco" blocks, the trial lists and shard specs, Slurm options and video flags as users write them.
mkdir -p "$seeds/mujoco_options" "$seeds/selection" "$seeds/slurm" "$seeds/video_flags"
for suite in benchmark/suites/mujoco-*.json; do
  /usr/bin/python3 -c 'import json,sys; print(json.dumps(json.load(open(sys.argv[1])).get("mujoco", {})))' "$suite" \
    > "$seeds/mujoco_options/$(basename "$suite")"
done
printf '\x000-3,17' > "$seeds/selection/trials"; printf '\x00all' > "$seeds/selection/all"
printf '\x011/4' > "$seeds/selection/shard"
printf 'short\n02:00:00\nrummage-paper\n4 2 0 2\n' > "$seeds/slurm/options"
printf -- '--video-width\x00640\x00--video-camera\x00both\x00--video-crf\x0023' > "$seeds/video_flags/flags"
# Seeds the program writes: a fitted prior, a generated domain, trial records.
rummage=$build/bin/rummage
mkdir -p "$seeds/prior" "$seeds/domain" "$seeds/results_line"
"$rummage" prior fit --catalog models/objects/catalog.json --training models/training/kitchen-example.json \
  -o "$seeds/prior/prior.json" >/dev/null
cat > "$seeds/domain/domain.json" <<'DOMAIN'
{"target": "cup", "containers": [{"name": "a", "interior": [0.4, 0.3, 0.3], "resolution": 0.02},
 {"name": "b", "interior": [0.6, 0.34, 0.3], "resolution": 0.02}],
 "objects": [{"type": "bowl", "container": 0, "box": [0, 0, 0, 0.16, 0.16, 0.08]},
             {"type": "cup", "container": 0, "box": [0.02, 0.2, 0, 0.1, 0.28, 0.1]},
             {"type": "can", "container": 1, "box": [0.3, 0.02, 0, 0.37, 0.09, 0.11]}]}
DOMAIN
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/suite.json" <<SUITE
{"name": "fuzz-seeds", "catalog": "$PWD/models/objects/catalog.json", "generator": {"name": "kitchen", "containers": 3},
 "policies": [{"name": "systematic"}, {"name": "sim", "params": {"samples": 20}}], "targets": [{"type": "cup"}],
 "trials": 2, "seed": 1}
SUITE
"$rummage" bench run "$work/suite.json" -o "$work/results" --no-progress >/dev/null
split -l 1 "$work/results/trials.jsonl" "$seeds/results_line/line-"

failed=0
for harness in catalog prior training container suite domain results_line urdf object_asset demo mujoco_options \
               selection slurm video_flags; do
  corpus=$build/fuzz-corpus/$harness
  mkdir -p "$corpus"
  log=$build/fuzz-$harness.log
  "$bin/${harness}_fuzzer" "$corpus" "$seeds/$harness" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$build/fuzz-$harness-" >"$log" 2>&1 &
  pid=$!
  status=0
  wait "$pid" || status=$?
  # libFuzzer ends without running exit handlers: remove the harness's scratch folder (tests/fuzz/fuzz_input.h).
  rm -rf "/dev/shm/rummage-fuzz-$pid" "/tmp/rummage-fuzz-$pid"
  if [ "$status" -eq 0 ]; then
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
    echo "fuzz: $harness: ${execs:-?} executions in ${seconds} s, no crash"
  else
    echo "fuzz: $harness: FAILED (see $log; the input is saved as $build/fuzz-$harness-*)" >&2
    tail -n 30 "$log" >&2
    failed=1
  fi
done
exit $failed
