#!/usr/bin/env bash
# ThreadSanitizer over the runner's threads and resume: builds the tsan preset's program, runs a shelf suite on two
# threads, kills it mid-run, resumes it on two threads, then runs a small MuJoCo suite with videos on two threads.
# Prints TSan's reports (if any) and exits 1 when there is one. Not part of CI (the build alone takes ~30 min on
# two cores); see docs/fuzzing.md.
set -euo pipefail
cd "$(dirname "$0")/.."
build=build/tsan
if [ "${RUMMAGE_TSAN_NO_BUILD:-0}" != 1 ]; then
  cmake --preset tsan >/dev/null
  cmake --build "$build" --target rummage
fi
rummage=$build/bin/rummage
work=$(mktemp -d)
trap 'cp "$work"/tsan.* /tmp/ 2>/dev/null; rm -rf "$work"' EXIT
export TSAN_OPTIONS="log_path=$work/tsan second_deadlock_stack=1 halt_on_error=0 exitcode=0 suppressions=$PWD/tests/tsan.supp"
catalog=$PWD/models/objects/catalog.json
cat > "$work/shelf.json" <<SUITE
{"name": "tsan-shelf", "world": "shelf", "catalog": "$catalog", "generator": {"name": "kitchen", "containers": 10},
 "policies": [{"name": "systematic"}, {"name": "sim-geom", "params": {"samples": 60}}, {"name": "info-gain"}],
 "targets": [{"type": "cup"}, {"type": "pot"}], "trials": 12, "seed": 3}
SUITE
cat > "$work/mujoco.json" <<SUITE
{"name": "tsan-mujoco", "world": "mujoco", "catalog": "$catalog", "generator": {"name": "kitchen", "containers": 3},
 "mujoco": {"width": 160, "height": 120}, "policies": [{"name": "systematic"}, {"name": "sim", "params": {"samples": 60}}],
 "targets": [{"type": "cup"}], "trials": 2, "seed": 3}
SUITE
"$rummage" bench run "$work/shelf.json" -o "$work/shelf" --threads 2 --no-progress >/dev/null 2>&1 &
pid=$!
for _ in $(seq 600); do
  [ -f "$work/shelf/trials.jsonl" ] && [ "$(wc -l < "$work/shelf/trials.jsonl")" -ge 20 ] && break
  sleep 0.5
done
kill -9 "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
before=$(wc -l < "$work/shelf/trials.jsonl")
"$rummage" bench run "$work/shelf.json" -o "$work/shelf" --threads 2 --no-progress
"$rummage" bench run "$work/mujoco.json" -o "$work/mujoco" --threads 2 --no-progress --video all \
  --video-width 128 --video-height 96
echo "tsan: shelf suite killed after $before of 72 trials and resumed; MuJoCo suite with videos on 2 threads"
reports=$(cat "$work"/tsan.* 2>/dev/null | grep -c '^WARNING: ThreadSanitizer' || true)
if [ "$reports" -gt 0 ]; then
  cat "$work"/tsan.*
  echo "tsan: $reports reports" >&2
  exit 1
fi
echo "tsan: no reports"
