#!/usr/bin/python3
"""Tracks the throughput that matters against committed baselines, with Google Benchmark's compare.py.

  bench_track.py run [--build DIR] [-o FILE] [--repetitions N]    the tracked benchmarks, as JSON
  bench_track.py check [--build DIR] [--baseline FILE]            them against a baseline: compare.py's table
  bench_track.py record [--build DIR] [--baseline FILE]           write (or refresh) this machine's baseline
  bench_track.py binaries OLD NEW [--rounds N]                    two builds' benchmark programs, interleaved
  bench_track.py commits OLD NEW [--rounds N]                     build two commits side by side, then as above
  bench_track.py ci [--build DIR] [--baseline FILE]               the fast check: fails only on a large,
                                                                  significant slowdown of the posterior chain

Baselines are machine-specific: `check` is meaningful on the machine that recorded the baseline, and says which
that was. On a shared, noisy machine the comparison that means something is `binaries` or `commits`: both
builds run on the same machine in alternating rounds, so drift and load fall on both alike.

`ci` divides the posterior chain's time by a reference benchmark of the same run (scalar maths that is not
Rummage's) and fails only when that ratio is more than --factor (2) times the baseline's and a one-sided
Mann-Whitney U test over the repetitions says so at p < 0.01. Run under /usr/bin/python3: compare.py needs
Debian's scipy (python3-scipy) and libbenchmark-tools.
"""
import argparse
import json
import os
import pathlib
import platform
import statistics
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
COMPARE_DIR = pathlib.Path("/usr/share/benchmark")  # libbenchmark-tools: compare.py and its gbench package
DEFAULT_BUILD = ROOT / "build" / "default"
DEFAULT_BASELINE = ROOT / "benchmark" / "baselines" / "debian12-2core.json"
PROGRAM = "bin/rummage_micro_benchmarks"

# What is tracked (the design card: sampler throughput, and the costs every trial pays), as one filter.
TRACKED = [
    "BM_ReferenceScalarMath",        # the same run's reference (ci divides by it)
    "BM_PosteriorChain/1000",        # the Metropolis-Hastings chain alone
    "BM_PosteriorFull",              # Ceres mode + Hessian + chain + ESS
    "BM_PackBitRows",                # packing one template into the unobserved space
    "BM_PackingPrecompute",
    "BM_FullQuery",                  # P(target in c) for a kitchen's containers
    "BM_RenderBare/320",             # MuJoCo + EGL render alone
    "BM_Observation/320",            # a look: render, segment, detect, map
    "BM_ArmCollisionCheck/1",        # the arm's focused collision check
    "BM_ArmPlanPath",                # one OMPL arm path
    "BM_VideoFrameBare/640",         # an encoded video frame
    "BM_VideoFrameRecorded/640",     # a recorded episode frame with its belief panel
    "BM_PolicyDecision/lookahead",   # the lookahead policy's first decision at its defaults
]
CHAIN, REFERENCE = "BM_PosteriorChain/1000", "BM_ReferenceScalarMath"
FAST = [REFERENCE, CHAIN]


def fail(message):
    print(f"bench_track: {message}", file=sys.stderr)
    sys.exit(2)


def benchmark_filter(names):
    return "^(" + "|".join(names) + ")(/real_time)?$"  # UseRealTime() benchmarks end in /real_time


def run_benchmarks(program, names, repetitions, min_time, interleave=True):
    """Runs program's benchmarks `names`; returns Google Benchmark's JSON (context + every repetition)."""
    if not os.access(program, os.X_OK):
        fail(f"{program}: no benchmark program (build it: cmake --build --preset default "
             f"--target rummage_micro_benchmarks)")
    with tempfile.NamedTemporaryFile(suffix=".json", delete=False) as out:
        path = out.name
    try:
        command = [str(program), f"--benchmark_filter={benchmark_filter(names)}",
                   f"--benchmark_repetitions={repetitions}", f"--benchmark_min_time={min_time}",
                   f"--benchmark_out={path}", "--benchmark_out_format=json", "--benchmark_format=console"]
        if interleave:
            command.append("--benchmark_enable_random_interleaving=true")
        print("bench_track: " + " ".join(command), file=sys.stderr)
        done = subprocess.run(command, stdout=sys.stderr)
        if done.returncode != 0:
            fail(f"{program} exited {done.returncode}")
        with open(path) as f:
            text = f.read()
        data = json.loads(text) if text.strip() else {}
        if not data.get("benchmarks"):
            fail(f"{program} ran no benchmark of {benchmark_filter(names)}")
        return data
    finally:
        os.unlink(path)


def with_aggregates(data):
    """data's repetitions, plus a mean and a median of each benchmark's, as compare.py shows them (-a)."""
    iterations = [b for b in data["benchmarks"] if b.get("run_type") == "iteration"]
    out = {"context": data["context"], "benchmarks": list(iterations)}
    for name in dict.fromkeys(b["name"] for b in iterations):
        runs = [b for b in iterations if b["name"] == name]
        for aggregate, statistic in (("mean", statistics.mean), ("median", statistics.median)):
            entry = dict(runs[0], name=f"{name}_{aggregate}", run_name=name, run_type="aggregate",
                         aggregate_name=aggregate, repetitions=len(runs))
            entry["real_time"] = statistic([b["real_time"] for b in runs])
            entry["cpu_time"] = statistic([b["cpu_time"] for b in runs])
            out["benchmarks"].append(entry)
    return out


def merge(runs):
    """One JSON of several runs of one program: the first context, every run's repetitions, their aggregates."""
    merged = {"context": runs[0]["context"], "benchmarks": []}
    for run in runs:
        merged["benchmarks"] += [b for b in run["benchmarks"] if b.get("run_type") == "iteration"]
    return with_aggregates(merged)


def write_json(data, path):
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_suffix(path.suffix + ".tmp")
    with open(temporary, "w") as f:
        json.dump(data, f, indent=1)
        f.write("\n")
    os.replace(temporary, path)  # never a half-written baseline


def compare_table(baseline, contender):
    """compare.py's table (time and CPU ratios, U-test p-values) of two JSON files."""
    if not (COMPARE_DIR / "compare.py").exists():
        fail(f"{COMPARE_DIR}/compare.py missing: apt-get install libbenchmark-tools")
    done = subprocess.run(["/usr/bin/python3", str(COMPARE_DIR / "compare.py"), "--no-color", "-a", "benchmarks",
                           str(baseline), str(contender)], capture_output=True, text=True)
    if done.returncode != 0:
        fail("compare.py failed: " + done.stderr.strip().splitlines()[-1] if done.stderr else "compare.py failed")
    return done.stdout


def times(data, name):
    """real_time of every repetition of benchmark `name`, in nanoseconds."""
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
    return [b["real_time"] * scale[b["time_unit"]] for b in data["benchmarks"]
            if b.get("run_type") == "iteration" and b["name"] == name]


def chain_ratio_check(data, baseline, factor):
    """The ci verdict: (ok, lines). Slow only if chain/reference > factor x the baseline's, significantly."""
    from scipy.stats import mannwhitneyu
    chain, reference = times(data, CHAIN), times(data, REFERENCE)
    base_chain, base_reference = times(baseline, CHAIN), times(baseline, REFERENCE)
    if not (chain and reference and base_chain and base_reference):
        fail(f"{CHAIN} or {REFERENCE} missing from the run or the baseline")
    ratio = statistics.median(chain) / statistics.median(reference)
    base_ratio = statistics.median(base_chain) / statistics.median(base_reference)
    # Is the chain slower than `factor` times what the baseline's ratio predicts from this run's reference?
    allowed = [factor * base_ratio * r for r in reference]
    p = mannwhitneyu(chain, allowed, alternative="greater").pvalue
    slower = ratio / base_ratio
    lines = [f"posterior chain / reference: {ratio:.3f} (baseline {base_ratio:.3f}): {slower:.2f}x the baseline's",
             f"one-sided U test, chain slower than {factor:g}x the baseline's ratio: p = {p:.4f} "
             f"({len(chain)} repetitions)"]
    return not (slower > factor and p < 0.01), lines


def build_commit(commit, where):
    """A worktree of `commit` at `where` with its benchmark program built (ccache shares objects across them)."""
    if not (where / ".git").exists():
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-f", str(where), commit], check=True,
                       stdout=sys.stderr)
    else:
        subprocess.run(["git", "-C", str(where), "checkout", "--detach", commit], check=True, stdout=sys.stderr)
    env = dict(os.environ, CCACHE_BASEDIR=str(where), CCACHE_NOHASHDIR="true")
    subprocess.run(["cmake", "--preset", "default"], cwd=where, check=True, env=env, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", "--preset", "default", "--target", "rummage_micro_benchmarks"], cwd=where,
                   check=True, env=env, stdout=sys.stderr)  # stdout is the comparison's alone
    return where / "build" / "default" / PROGRAM


def interleaved(old_program, new_program, rounds, names, repetitions, min_time):
    old_runs, new_runs = [], []
    for k in range(rounds):
        print(f"bench_track: round {k + 1} of {rounds}", file=sys.stderr)
        old_runs.append(run_benchmarks(old_program, names, repetitions, min_time))
        new_runs.append(run_benchmarks(new_program, names, repetitions, min_time))
    return merge(old_runs), merge(new_runs)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("mode", choices=["run", "check", "record", "binaries", "commits", "ci"])
    parser.add_argument("old", nargs="?", help="binaries/commits: the reference (a program, or a commit)")
    parser.add_argument("new", nargs="?", help="binaries/commits: the contender")
    parser.add_argument("--build", default=str(DEFAULT_BUILD), help="the build folder (default build/default)")
    parser.add_argument("--baseline", default=str(DEFAULT_BASELINE))
    parser.add_argument("-o", "--output", help="run: where to write the JSON (default: stdout)")
    parser.add_argument("--repetitions", type=int, default=9, help="per benchmark and round (9+ for the U test)")
    parser.add_argument("--min-time", type=float, default=0.1, help="seconds per repetition, at least")
    parser.add_argument("--rounds", type=int, default=2, help="binaries/commits: alternating runs of each")
    parser.add_argument("--factor", type=float, default=2.0, help="ci: the slowdown that fails")
    args = parser.parse_args()
    if args.repetitions < 2 or args.rounds < 1 or args.min_time <= 0 or args.factor <= 1:
        fail("--repetitions >= 2, --rounds >= 1, --min-time > 0 and --factor > 1")
    program = pathlib.Path(args.build) / PROGRAM

    if args.mode == "run":
        data = run_benchmarks(program, TRACKED, args.repetitions, args.min_time)
        if args.output:
            write_json(data, args.output)
        else:
            json.dump(data, sys.stdout, indent=1)
        return 0
    if args.mode == "record":
        data = run_benchmarks(program, TRACKED, args.repetitions, args.min_time)
        data["context"]["recorded_on"] = platform.node()
        write_json(data, args.baseline)
        print(f"bench_track: wrote {args.baseline}")
        return 0
    if args.mode in ("check", "ci"):
        if not pathlib.Path(args.baseline).exists():
            fail(f"{args.baseline}: no baseline (bench_track.py record writes one)")
        with open(args.baseline) as f:
            baseline = json.load(f)
        names = FAST if args.mode == "ci" else TRACKED
        data = run_benchmarks(program, names, args.repetitions, args.min_time)
        with tempfile.TemporaryDirectory() as tmp:
            run_path = pathlib.Path(tmp) / "run.json"
            write_json(with_aggregates(data), run_path)
            base_path = pathlib.Path(tmp) / "baseline.json"
            kept = [b for b in baseline["benchmarks"] if b.get("run_type") == "iteration" and
                    b["name"].removesuffix("/real_time") in names]
            write_json(with_aggregates({"context": baseline["context"], "benchmarks": kept}), base_path)
            print(f"baseline: {args.baseline} (recorded on {baseline['context'].get('recorded_on', '?')}, "
                  f"{baseline['context'].get('num_cpus', '?')} CPUs); this run on {platform.node()}")
            print(compare_table(base_path, run_path))
        if args.mode == "ci":
            ok, lines = chain_ratio_check(data, baseline, args.factor)
            print("\n".join(lines))
            print("throughput check: " + ("passed" if ok else f"FAILED: over {args.factor:g}x slower"))
            return 0 if ok else 1
        return 0
    if not args.old or not args.new:
        fail(f"{args.mode} needs OLD and NEW")
    if args.mode == "commits":
        scratch = pathlib.Path(tempfile.gettempdir()) / "rummage-bench-track"
        old_program = build_commit(args.old, scratch / "old")
        new_program = build_commit(args.new, scratch / "new")
    else:
        old_program, new_program = pathlib.Path(args.old), pathlib.Path(args.new)
    old, new = interleaved(old_program, new_program, args.rounds, TRACKED, args.repetitions, args.min_time)
    with tempfile.TemporaryDirectory() as tmp:
        write_json(old, pathlib.Path(tmp) / "old.json")
        write_json(new, pathlib.Path(tmp) / "new.json")
        print(f"old: {old_program}\nnew: {new_program}\n({args.rounds} alternating rounds of "
              f"{args.repetitions} repetitions each, on {platform.node()})")
        print(compare_table(pathlib.Path(tmp) / "old.json", pathlib.Path(tmp) / "new.json"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
