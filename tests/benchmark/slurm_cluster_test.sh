#!/usr/bin/env bash
# A real single-node Slurm cluster (munged, slurmctld, slurmd from Debian's slurm-wlm and munge, all under a
# temporary folder) runs a reduced paper suite as a 4-shard job array submitted by `rummage bench slurm`. One shard
# is killed with SIGKILL while it runs; submitting again must send only the shards left, and the merged result must
# equal the single-machine run of the same suite, as must a 1-task array's. Every daemon started here is stopped by
# its pid.
# Usage: slurm_cluster_test.sh RUMMAGE SOURCE_DIR      (exit 77 = skipped, with the reason on stdout)
set -euo pipefail
rummage=$1
source_dir=$2

skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAILED: $*" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || skip "starting munged, slurmctld and slurmd needs root (run the tests as root to include it)"
for program in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v "$program" >/dev/null || [ -x "/usr/sbin/$program" ] ||
    fail "$program is missing: scripts/install-deps.sh installs slurm-wlm and munge"
done
id munge >/dev/null 2>&1 || fail "no user munge: scripts/install-deps.sh installs munge"
# slurmd reads the CPUs from sysfs (hwloc) and will not start without a cgroup file system (22.05 initialises its
# cgroup plugin whatever the task and process tracking plugins): neither is there in a bare chroot.
[ -d /sys/devices/system/cpu ] || skip "no sysfs CPU topology at /sys/devices/system/cpu (a chroot?): slurmd cannot see the CPUs"
[ -n "$(ls -A /sys/fs/cgroup 2>/dev/null)" ] || skip "no cgroup file system at /sys/fs/cgroup (a chroot?): slurmd 22.05 will not start"
export PATH="/usr/sbin:$PATH"

work=$(mktemp -d /tmp/rummage-slurm.XXXXXX)
chmod 755 "$work"
stop_daemons() {
  # Jobs first (on a failure path tasks may still run in the folder about to be removed), then the daemons.
  if [ -s "$work/slurmctld.pid" ]; then
    scancel --quiet --user=root 2>/dev/null || true
    for _ in $(seq 100); do [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break; sleep 0.1; done
  fi
  for file in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munge/munged.pid"; do
    [ -s "$file" ] || continue
    pid=$(cat "$file")
    kill "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
}
show_logs() {
  for log in "$work"/*.log "$work"/munge/munged.log "$work"/results/slurm/*.log; do
    [ -f "$log" ] && { echo "--- $log"; tail -n 20 "$log"; }
  done
  return 0
}
finish() {
  status=$?
  [ "$status" -eq 0 ] || [ "$status" -eq 77 ] || show_logs
  stop_daemons
  rm -rf "$work"
  exit "$status"
}
trap finish EXIT

# munged wants its socket folder owned by it, writable only by it and searchable by all.
mkdir -p "$work/munge"
chown munge:munge "$work/munge"
chmod 711 "$work/munge"
[ -s /etc/munge/munge.key ] || fail "/etc/munge/munge.key is missing (the munge package creates it)"
socket=$work/munge/munge.socket
runuser -u munge -- /usr/sbin/munged --socket="$socket" --pid-file="$work/munge/munged.pid" \
  --log-file="$work/munge/munged.log" --seed-file="$work/munge/munged.seed" </dev/null >"$work/munged.out" 2>&1 ||
  fail "munged did not start: $(cat "$work/munged.out")"

mkdir -p "$work/state" "$work/spool"
export SLURM_CONF=$work/slurm.conf
cat >"$SLURM_CONF" <<CONF
ClusterName=rummagetest
SlurmctldHost=localhost
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
JobCompType=jobcomp/none
MailProg=/bin/true
AccountingStorageType=accounting_storage/none
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
NodeName=localhost CPUs=2 State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
# The daemons keep inherited descriptors open: their output goes to files, never to a pipe of the caller.
slurmctld -i </dev/null >"$work/slurmctld.out" 2>&1 || fail "slurmctld did not start: $(cat "$work/slurmctld.out")"
slurmd -N localhost </dev/null >"$work/slurmd.out" 2>&1 || fail "slurmd did not start: $(cat "$work/slurmd.out")"
for _ in $(seq 150); do
  state=$(sinfo -h -n localhost -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || fail "the node did not become idle within 30 s (sinfo: '$state')"
echo "slurm: one-node cluster up"

# The reduced paper suite (Sec. IV: 10 containers, a small and a large target, the paper's three policies).
cat >"$work/suite.json" <<SUITE
{"name": "paper-fig4-slurm", "world": "shelf", "catalog": "$source_dir/models/objects/catalog.json",
 "generator": {"name": "kitchen", "containers": 10, "training_containers": 9, "resolution": 0.02},
 "policies": [{"name": "systematic", "label": "Systematic"}, {"name": "sim", "label": "Sim"},
              {"name": "sim-geom", "label": "Sim+Geom"}],
 "targets": [{"type": "cup", "label": "small"}, {"type": "pot", "label": "large"}],
 "trials": 200, "seed": 2013, "max_removals": 200}
SUITE

start=$SECONDS
"$rummage" bench run "$work/suite.json" -o "$work/single" --threads 1 --no-progress >/dev/null
single_seconds=$((SECONDS - start))

wait_for_array() {  # until no job of ours is pending or running
  for _ in $(seq 1200); do
    [ -z "$(squeue -h -o %i 2>/dev/null)" ] && return 0
    sleep 0.25
  done
  fail "the job array did not finish within 5 minutes: $(squeue 2>&1)"
}

start=$SECONDS
"$rummage" bench slurm "$work/suite.json" -o "$work/results" --shards 4 --cpus-per-task 1 >"$work/submit-1.out"
grep -q "^#SBATCH --array=0-3$" "$work/results/slurm/array.sbatch" || fail "first array is not 0-3: $(cat "$work/results/slurm/array.sbatch")"
# Kill shard 2 with SIGKILL once it has recorded some trials (it is the third to run with two CPUs).
records=$work/results/shard-2-of-4/trials.jsonl
for _ in $(seq 2400); do
  [ -s "$records" ] && [ "$(wc -l <"$records")" -ge 20 ] && break
  sleep 0.05
done
shard_pid=$(pgrep -f -- "-o '?$work/results'? --shard 2/4" | head -n 1 || true)
[ -n "$shard_pid" ] || fail "shard 2 finished or never started before it could be killed; the test would prove less"
kill -9 "$shard_pid"
wait_for_array
"$rummage" bench status "$work/results" >"$work/status-1.out"
grep -Eq "^shard +2: partial" "$work/status-1.out" && [ "$(grep -c complete "$work/status-1.out")" -eq 3 ] ||
  fail "status after the kill is not 'shard 2 partial, three complete': $(cat "$work/status-1.out")"
"$rummage" bench merge "$work/results" >/dev/null 2>"$work/merge-early.err" &&
  fail "merging succeeded with a killed shard: $(cat "$work/status-1.out")"
grep -q "shard 2" "$work/merge-early.err" || fail "merge did not name the incomplete shard 2: $(cat "$work/merge-early.err")"

# Submitting again sends only what is left, and the shard resumes.
"$rummage" bench slurm "$work/suite.json" -o "$work/results" --shards 4 --cpus-per-task 1 >"$work/submit-2.out"
grep -q "^#SBATCH --array=2$" "$work/results/slurm/array.sbatch" ||
  fail "the second array is not only shard 2: $(grep array= "$work/results/slurm/array.sbatch")"
wait_for_array
sharded_seconds=$((SECONDS - start))
"$rummage" bench merge "$work/results" >/dev/null

# The same suite as one array task, for the per-shard overhead (set-up and prior fit are repeated by every shard).
start=$SECONDS
"$rummage" bench slurm "$work/suite.json" -o "$work/one-shard" --shards 1 --cpus-per-task 1 >/dev/null
wait_for_array
one_shard_seconds=$((SECONDS - start))
"$rummage" bench merge "$work/one-shard" >/dev/null

compare() {  # compare SINGLE MERGED
python3 - "$1" "$2" <<'COMPARE'
import json, sys
def records(path):
    out = {}
    for line in open(path):
        if line.strip():
            record = json.loads(line)
            record.pop("timing", None)  # wall-clock times differ from machine to machine
            assert record["trial"] not in out, f"{path}: trial {record['trial']} twice"
            out[record["trial"]] = record
    return out
single, merged = records(sys.argv[1]), records(sys.argv[2])
if single != merged:
    differ = sorted(t for t in set(single) | set(merged) if single.get(t) != merged.get(t))
    sys.exit(f"merged run differs from the single-machine run in {len(differ)} trials, first {differ[:5]}")
print(f"slurm: {sys.argv[2]}: {len(merged)} trials equal the single-machine run")
COMPARE
}
compare "$work/single/trials.jsonl" "$work/results/trials.jsonl"
compare "$work/single/trials.jsonl" "$work/one-shard/trials.jsonl"
echo "slurm: wall time: single machine ${single_seconds} s; 1 array task ${one_shard_seconds} s;" \
  "4 shards with one killed and resubmitted ${sharded_seconds} s"
