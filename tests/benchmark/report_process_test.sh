#!/usr/bin/env bash
# `rummage bench report` and its plotting child: killing rummage (kill -9) leaves no python3 behind writing figures,
# and a full disk gives one line and exit 2 instead of a Python traceback.
# Usage: report_process_test.sh RUMMAGE SOURCE_DIR
set -euo pipefail
rummage=$1
source_dir=$2
work=$(mktemp -d)
cleanup() { if mountpoint -q "$work/full" 2>/dev/null; then umount "$work/full" || true; fi; rm -rf "$work"; }
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cat > "$work/suite.json" <<SUITE
{"name": "report-process", "catalog": "$source_dir/models/objects/catalog.json",
 "generator": {"name": "kitchen", "containers": 4}, "targets": [{"type": "cup"}], "trials": 4, "seed": 1,
 "policies": [{"name": "systematic"}, {"name": "sim", "params": {"samples": 40}}]}
SUITE
"$rummage" bench run "$work/suite.json" -o "$work/results" --no-progress >/dev/null

# kill -9 while the plot script runs: the child must die with its parent.
"$rummage" bench report "$work/results" >/dev/null 2>&1 &
parent=$!
child=""
for _ in $(seq 1 200); do
  child=$( (ps -o pid= --ppid "$parent" 2>/dev/null || true) | tr -d " " | head -n 1)
  [ -n "$child" ] && break
  sleep 0.02
done
[ -n "$child" ] || fail "no plotting child seen"
kill -9 "$parent"
wait "$parent" 2>/dev/null || true
for _ in $(seq 1 100); do
  kill -0 "$child" 2>/dev/null || break
  sleep 0.05
done
if kill -0 "$child" 2>/dev/null; then
  kill -9 "$child"
  fail "the plotting process $child outlived its killed parent"
fi

# A disk too small for the figures: one line, exit 2.
if [ "$(id -u)" -eq 0 ] && mkdir -p "$work/full" && mount -t tmpfs -o size=96k tmpfs "$work/full" 2>/dev/null; then
  cp "$work/results/context.json" "$work/results/trials.jsonl" "$work/full/"
  set +e
  err=$("$rummage" bench report "$work/full" 2>&1 >/dev/null)
  code=$?
  set -e
  [ "$code" -eq 2 ] || fail "full disk: expected exit 2, got $code: $err"
  [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || fail "full disk: not one line: $err"
  printf '%s' "$err" | grep -q "No space left on device" || fail "full disk: the reason is missing: $err"
else
  echo "report process test: full-disk case skipped (needs root to mount a small tmpfs)"
fi
echo "report process test passed"
