#!/usr/bin/env bash
# Long runs and faults of a pr2-arm suite (benchmark/suites/mujoco-pr2.json), measured, not asserted by a unit test
# (they take minutes). Each part prints one result line; the script exits non-zero if a check fails.
#   rss      bench run of 200 trials on 2 threads: the process's resident memory after every 20 trials
#   kill     kill -9 during a removal, then resume: records equal to an uninterrupted run (timing left out)
#   threads  the same trials on 1 and on 2 threads: equal records
#   loaded   the same trials on 2 threads, filmed (--video all), while two busy processes load both cores: records
#            equal to the unloaded 1-thread run's (arm paths are planned to a work budget, not a time limit)
#   disk     a results folder on a 2 MB tmpfs that fills while a video is written (root only)
# Usage: scripts/arm_soak.sh BUILD_BIN_DIR [rss|kill|threads|loaded|disk|all]
# SOAK_SUITE=FILE (a suite under benchmark/suites; mujoco-pr2.json by default) measures another suite, e.g. the
# scripted twin mujoco-pr2-scripted.json beside the arm's, to tell the arm's memory from the rendered world's.
set -euo pipefail
bin="$1"; what="${2:-all}"
here="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d /var/tmp/rummage-arm-soak.XXXXXX)"
cleanup() { mountpoint -q "$work/tmpfs" 2>/dev/null && umount "$work/tmpfs"; rm -rf "$work"; }
trap cleanup EXIT
rummage="$bin/rummage"
failed=0
# The shipped suite with `trials` domains, written beside the shipped suites' folder layout (a/b/ under a link).
suite_with() {  # suite_with TRIALS FILE
  mkdir -p "$work/a/b"; ln -sfn "$here/models" "$work/models"
  /usr/bin/python3 - "$here/benchmark/suites/${SOAK_SUITE:-mujoco-pr2.json}" "$1" "$2" <<'PY'
import json, sys
suite = json.load(open(sys.argv[1]))
suite["trials"] = int(sys.argv[2])
suite["name"] = "mujoco-pr2-soak"
json.dump(suite, open(sys.argv[3], "w"), indent=1)
PY
}
records() {  # records DIR: the records sorted by trial, without their wall-clock timing
  /usr/bin/python3 - "$1/trials.jsonl" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
for r in sorted(rows, key=lambda r: r["trial"]):
    r.pop("timing", None)
    print(json.dumps(r, sort_keys=True))
PY
}
lines() { [ -f "$1" ] && wc -l < "$1" || echo 0; }

if [ "$what" = rss ] || [ "$what" = all ]; then
  suite_with 25 "$work/a/b/rss.json"  # 25 domains x 2 targets x 4 policies = 200 trials
  "$rummage" bench run "$work/a/b/rss.json" -o "$work/rss" --threads 2 --no-progress >/dev/null 2>"$work/rss.err" &
  pid=$!
  samples=""
  heap=""
  next=20
  while kill -0 "$pid" 2>/dev/null; do
    done_now=$(lines "$work/rss/trials.jsonl")
    if [ "$done_now" -ge "$next" ]; then
      # Resident memory, and of it what is anonymous (the heap, Mesa's buffers) and what is mapped files.
      read -r rss anon file < <(awk '/VmRSS/ {r=$2} /RssAnon/ {a=$2} /RssFile/ {f=$2} END {print r+0, a+0, f+0}' \
                                  "/proc/$pid/status" 2>/dev/null || echo "0 0 0")
      samples="$samples $done_now:$((rss / 1024))($((anon / 1024))+$((file / 1024)))"
      # What malloc holds for the program, against what it took from the system (glibc's malloc_stats, called
      # through gdb, prints both to the program's stderr): in-use flat while RSS grows is the allocator keeping
      # freed memory, not a leak.
      if command -v gdb >/dev/null; then
        gdb -p "$pid" -batch -ex 'call (void) malloc_stats()' >/dev/null 2>&1 || true
        in_use=$(awk '/^Total/ {t=1} t && /in use bytes/ {v=$NF} END {print v+0}' "$work/rss.err")
        system=$(awk '/^Total/ {t=1} t && /system bytes/ {v=$NF} END {print v+0}' "$work/rss.err")
        heap="$heap $done_now:$((in_use / 1048576))/$((system / 1048576))"
      fi
      next=$((next + 20))
    fi
    sleep 1
  done
  wait "$pid"
  echo "rss: trials:MiB (anonymous+file) of the process (2 workers) after each 20 trials:$samples"
  [ -n "$heap" ] && echo "rss: trials:MiB malloc holds in use / has from the system:$heap"
fi

if [ "$what" = kill ] || [ "$what" = threads ] || [ "$what" = loaded ] || [ "$what" = all ]; then
  suite_with 2 "$work/a/b/small.json"  # 16 trials
  "$rummage" bench run "$work/a/b/small.json" -o "$work/one" --threads 1 --no-progress >/dev/null
fi

if [ "$what" = kill ] || [ "$what" = all ]; then
  "$rummage" bench run "$work/a/b/small.json" -o "$work/killed" --threads 1 --no-progress >/dev/null 2>&1 &
  pid=$!
  # Kill 1.5 s after the third record arrives: a pr2-arm trial spends most of its time removing.
  while [ "$(lines "$work/killed/trials.jsonl")" -lt 3 ] && kill -0 "$pid" 2>/dev/null; do sleep 0.1; done
  sleep 1.5
  kill -9 "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  before=$(lines "$work/killed/trials.jsonl")
  "$rummage" bench run "$work/a/b/small.json" -o "$work/killed" --threads 1 --no-progress >/dev/null
  if diff <(records "$work/one") <(records "$work/killed") >/dev/null; then
    echo "kill: killed with $before of 16 records on disk, resumed: all 16 records equal the uninterrupted run's"
  else
    echo "kill: FAILED: the resumed records differ from the uninterrupted run's"; failed=1
    differing=$(diff <(records "$work/one") <(records "$work/killed") | grep -c '^<' || true)
    echo "kill: $differing of 16 records differ; the first:"
    { diff <(records "$work/one") <(records "$work/killed") || true; } | head -c 2000; echo
  fi
fi

if [ "$what" = threads ] || [ "$what" = all ]; then
  "$rummage" bench run "$work/a/b/small.json" -o "$work/two" --threads 2 --no-progress >/dev/null
  if diff <(records "$work/one") <(records "$work/two") >/dev/null; then
    echo "threads: 16 records equal on 1 and on 2 threads"
  else
    differing=$(diff <(records "$work/one") <(records "$work/two") | grep -c '^<' || true)
    echo "threads: FAILED: $differing of 16 records differ between 1 and 2 threads"; failed=1
  fi
fi

if [ "$what" = loaded ] || [ "$what" = all ]; then
  hogs=()
  for _ in 1 2; do /usr/bin/python3 -c 'while True: pass' & hogs+=($!); done
  "$rummage" bench run "$work/a/b/small.json" -o "$work/loaded" --threads 2 --video all --no-progress >/dev/null 2>&1
  kill "${hogs[@]}" 2>/dev/null || true
  wait "${hogs[@]}" 2>/dev/null || true
  guarded=$(grep -c arm_planning_time_guard "$work/loaded/trials.jsonl" || true)
  if diff <(records "$work/one") <(records "$work/loaded") >/dev/null; then
    echo "loaded: 16 records on 2 threads, filmed, under two busy processes, equal the unloaded 1-thread run's" \
         "($guarded records with a time-guard warning)"
  else
    differing=$(diff <(records "$work/one") <(records "$work/loaded") | grep -c '^<' || true)
    echo "loaded: FAILED: $differing of 16 records differ ($guarded with a time-guard warning)"; failed=1
  fi
fi

if [ "$what" = disk ] || [ "$what" = all ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "disk: skipped (needs root to mount a tmpfs)"
  else
    suite_with 1 "$work/a/b/disk.json"
    mkdir -p "$work/tmpfs"
    mount -t tmpfs -o size=2m tmpfs "$work/tmpfs"
    set +e
    out=$("$rummage" bench run "$work/a/b/disk.json" -o "$work/tmpfs/results" --threads 1 --no-progress \
          --video all --video-width 1280 --video-height 720 2>&1 >/dev/null)
    code=$?
    err=$(grep '^rummage:' <<<"$out" || true)  # the error, without the rendering notice every rendered run prints
    set -e
    # The video being written when the disk filled must not be left under its final name; those of trials that
    # finished before are whole, as are the records.
    failed_video=$(grep -o '[^ ]*\.mp4' <<<"$err" | head -n 1 || true)
    left=$([ -n "$failed_video" ] && [ -e "$failed_video" ] && echo yes || echo no)
    finished=$(find "$work/tmpfs/results/videos" -name '*.mp4' 2>/dev/null | wc -l)
    torn=$(/usr/bin/python3 -c '
import json, sys
bad = 0
for line in open(sys.argv[1]):
    try: json.loads(line)
    except ValueError: bad += 1
print(bad)' "$work/tmpfs/results/trials.jsonl" 2>/dev/null || echo 0)
    records_done=$(lines "$work/tmpfs/results/trials.jsonl")
    if [ "$code" -ne 0 ] && [ -n "$failed_video" ] && [ "$left" = no ] && [ "$torn" -eq 0 ] &&
       [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ]; then
      echo "disk: exit $code; $records_done whole records and $finished whole videos of the trials before; the video" \
           "being written not under its final name; one line: $err"
    else
      echo "disk: FAILED: exit $code, failed video left: $left, $torn torn records, message: $err"; failed=1
    fi
  fi
fi
exit $failed
