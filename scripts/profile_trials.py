#!/usr/bin/env python3
"""Where a suite's trials spend their time, by stage (issue 25's "profile first").

    python3 scripts/profile_trials.py SUITE [--trials 12] [--rummage build/default/bin/rummage] [-o table.md]

Runs the first --trials trials of SUITE on one thread twice: once as they are, for the wall time, and once under
`perf record` (call stacks by DWARF unwinding, 99 samples a second; copying the stacks slows the run by about a
quarter). It sorts every sample into one stage by the frames on its stack: world creation,
perception, belief updates, policy decisions, the arm's removal planning by stage (stands, grasp IK, pregrasp IK,
OMPL paths, retreat) and the planning that cost queries ask for, the physics of executed removals, and the rest.
It prints a Markdown table: each stage's share of the samples and its seconds per trial (that share of the
unprofiled run's wall time). The records go to a temporary folder and are thrown away.

Needs Linux perf (Debian: `apt-get install linux-perf`) and permission to sample the program (root, or
kernel.perf_event_paranoid <= 2). Samples outside the trials (loading the suite, fitting the prior) and samples
whose stack could not be unwound down to their trial share the last row.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

# First rule whose every pattern occurs in a sample's stack (as a substring of a frame's symbol) names its stage.
# More specific rules come first: the grasp IK inside removal planning before removal planning itself.
STAGES = [
    ("arm planning for cost queries", ["ActionCost", "ArmManipulator::PlanRemoval"]),
    ("arm planning: stands", ["ArmManipulator::PlanRemoval", "ArmManipulator::StandFits"]),
    ("arm planning: grasp IK", ["ArmManipulator::PlanRemoval", "ArmManipulator::GraspIk"]),
    ("arm planning: pregrasp IK", ["ArmManipulator::PlanRemoval", "ArmManipulator::PregraspIk"]),
    ("arm planning: OMPL paths", ["ArmManipulator::PlanRemoval", "ArmManipulator::Paths"]),
    ("arm planning: retreat", ["ArmManipulator::PlanRemoval", "ArmManipulator::RetreatClear"]),
    ("arm planning: other", ["ArmManipulator::PlanRemoval"]),
    ("arm execution (physics)", ["ArmRemover::Execute"]),
    ("perception (looks)", ["MujocoWorld::Look"]),
    ("perception (looks)", ["ObjectsInView"]),
    ("belief updates", ["SearchBelief::Apply"]),
    ("policy decisions", ["::Choose"]),
    ("world creation", ["BuildTrialWorld"]),
    ("other trial work", ["RunTrial"]),
]
NOT_ATTRIBUTED = "outside the trials (start-up), or a stack not unwound to its trial"


def read_stacks(lines):
    """perf script -F ip,sym output: one frame a line ("ip symbol"), samples separated by blank lines."""
    stacks, current = [], []
    for line in lines:
        line = line.strip()
        if not line:
            if current:
                stacks.append(current)
                current = []
            continue
        parts = line.split(None, 1)
        current.append(parts[1] if len(parts) > 1 else "")
    if current:
        stacks.append(current)
    return stacks


def stage_of(stack):
    for name, patterns in STAGES:
        if all(any(p in frame for frame in stack) for p in patterns):
            return name
    return NOT_ATTRIBUTED


def aggregate(stacks):
    """Samples per stage, in the order STAGES lists them (not attributed last); stages with no sample left out."""
    counts = {}
    for stack in stacks:
        name = stage_of(stack)
        counts[name] = counts.get(name, 0) + 1
    order = [name for name, _ in STAGES] + [NOT_ATTRIBUTED]
    seen = []
    for name in order:
        if name in counts and name not in seen:
            seen.append(name)
    return [(name, counts[name]) for name in seen]


def table(rows, wall_s, trials):
    total = sum(n for _, n in rows) or 1
    out = ["| stage | share of samples | s per trial |", "|---|---:|---:|"]
    for name, n in rows:
        share = n / total
        out.append(f"| {name} | {100 * share:.1f} % | {share * wall_s / trials:.3f} |")
    out.append(f"| all ({total} samples, {trials} trials, {wall_s:.1f} s) | 100 % | {wall_s / trials:.3f} |")
    return "\n".join(out)


def run_trials(command):
    """Runs a bench run command; returns (trials it ran, seconds it took) as its summary line says."""
    run = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if run.returncode != 0:
        last = (run.stderr.strip().splitlines() or ["(no message)"])[-1]
        sys.exit(f"profile_trials: {command[0]}: the run failed: {last}")
    done = re.search(r"(\d+) new in ([0-9.]+) s", run.stdout + run.stderr)
    if not done:
        sys.exit("profile_trials: the run did not say how many trials it ran")
    if int(done.group(1)) == 0:
        sys.exit("profile_trials: the run ran no trial (are they all done in that folder?)")
    return int(done.group(1)), float(done.group(2))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("suite")
    parser.add_argument("--trials", type=int, default=12)
    parser.add_argument("--rummage", default="build/default/bin/rummage")
    parser.add_argument("-o", "--output", help="also write the table to this file")
    args = parser.parse_args()
    if args.trials < 1:
        sys.exit("profile_trials: --trials must be at least 1")
    if shutil.which("perf") is None:
        sys.exit("profile_trials: perf not found (Debian: apt-get install linux-perf)")
    if not os.access(args.rummage, os.X_OK):
        sys.exit(f"profile_trials: {args.rummage}: no rummage program there (build first, or pass --rummage)")
    with tempfile.TemporaryDirectory(prefix="rummage-profile-") as tmp:
        run = ["bench", "run", args.suite, "--threads", "1", "--stop-after", str(args.trials), "-o"]
        trials, wall_s = run_trials([args.rummage] + run + [os.path.join(tmp, "timed")])
        data = os.path.join(tmp, "perf.data")
        profiled, _ = run_trials(["perf", "record", "-q", "-F", "99", "--call-graph", "dwarf,65528", "-o", data,
                                  "--", args.rummage] + run + [os.path.join(tmp, "profiled")])
        if profiled != trials:
            sys.exit(f"profile_trials: the profiled run ran {profiled} trials, the timed one {trials}")
        script = subprocess.run(["perf", "script", "-i", data, "-F", "ip,sym"], stdout=subprocess.PIPE,
                                stderr=subprocess.DEVNULL, text=True)
        if script.returncode != 0:
            sys.exit("profile_trials: perf script could not read the samples")
        rows = aggregate(read_stacks(script.stdout.splitlines()))
    text = table(rows, wall_s, trials)
    print(text)
    if args.output:
        with open(args.output + ".tmp", "w") as f:
            f.write(text + "\n")
        os.replace(args.output + ".tmp", args.output)


if __name__ == "__main__":
    main()
