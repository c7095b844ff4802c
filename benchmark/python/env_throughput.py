#!/usr/bin/env python3
"""Throughput of the Python module against C++ (issue 26's goals), measured side by side in one run:

  episodes  an episode loop in Python over rummage.make with a C++ policy, against C++ RunEpisode on the same
            trials (goal: >= 0.8x);
  vector    steps per second of rummage.VectorEnv against n (goal: 2 worlds >= 1.6x 1 world, MuJoCo worlds);
  import    seconds to import rummage in a fresh python3 (goal: <= 0.5 s);
  gil       the C++ sim-geom's milliseconds per decision in a 2-thread suite run alone, and beside a Python policy
            that holds the GIL for 5 ms at every decision (C++ policies must not wait for Python ones).

Usage: PYTHONPATH=<build>/lib/python3.11/dist-packages benchmark/python/env_throughput.py [episodes|vector|import]...
       [--trials N] [--rounds R] [--task ID] [--vector-task ID] [--steps S] [--json FILE]
Rounds alternate the two sides, so a busy machine slows both alike; the ratio is of the medians.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import rummage


def python_loop(task, policy_name, trials):
    env = rummage.make(task)
    decisions = 0
    for t in trials:
        env.reset(seed=t)
        policy = rummage.make_policy(policy_name)
        policy.reset(env.context)
        done = False
        while not done:
            decision = policy.choose(env.context)
            _, _, terminated, truncated, _ = env.step(env.action_index(decision.action))
            decisions += 1
            done = terminated or truncated
    env.close()
    return decisions


def bench_episodes(args):
    trials = list(range(args.trials))
    py_rates, cpp_rates = [], []
    for _ in range(args.rounds):
        start = time.perf_counter()
        n_cpp = rummage._rummage._cpp_episodes(args.task, args.policy, trials)
        cpp_rates.append(n_cpp / (time.perf_counter() - start))
        start = time.perf_counter()
        n_py = python_loop(args.task, args.policy, trials)
        py_rates.append(n_py / (time.perf_counter() - start))
        assert n_py == n_cpp, (n_py, n_cpp)  # the same decisions, so the same episodes
    cpp, py = statistics.median(cpp_rates), statistics.median(py_rates)
    print(f"episodes: {args.task}, {args.policy}, {len(trials)} trials x {args.rounds} rounds: C++ RunEpisode "
          f"{cpp:.1f} decisions/s, Python loop {py:.1f} decisions/s, ratio {py / cpp:.2f} (goal >= 0.8)")
    return {"task": args.task, "policy": args.policy, "trials": len(trials), "decisions": n_cpp,
            "cpp_decisions_per_s": cpp, "python_decisions_per_s": py, "ratio": py / cpp}


def vector_rate(task, n, steps):
    vec = rummage.VectorEnv(task, n)
    obs, infos = vec.reset(seed=0)
    mask = infos["action_mask"]
    start = time.perf_counter()
    for _ in range(steps):
        actions = np.array([np.flatnonzero(mask[i])[0] for i in range(n)])  # the first allowed action
        obs, _, _, _, infos = vec.step(actions)
        mask = infos["action_mask"]
    rate = n * steps / (time.perf_counter() - start)
    vec.close()
    return rate


def bench_vector(args):
    rates = {1: [], 2: []}
    for _ in range(args.rounds):
        for n in (1, 2):
            rates[n].append(vector_rate(args.vector_task, n, args.steps))
    one, two = statistics.median(rates[1]), statistics.median(rates[2])
    print(f"vector: {args.vector_task}, {args.steps} steps x {args.rounds} rounds: 1 world {one:.2f} steps/s, "
          f"2 worlds {two:.2f} steps/s, ratio {two / one:.2f} (goal >= 1.6)")
    return {"task": args.vector_task, "steps": args.steps, "steps_per_s": {"1": one, "2": two}, "ratio": two / one}


def bench_import(args):
    times = []
    for _ in range(max(3, args.rounds)):
        out = subprocess.run([sys.executable, "-c", "import time; t = time.perf_counter(); import rummage; "
                              "print(time.perf_counter() - t)"], capture_output=True, text=True, check=True)
        times.append(float(out.stdout))
    median = statistics.median(times)
    print(f"import: median {median:.3f} s over {len(times)} fresh interpreters (goal <= 0.5 s)")
    return {"seconds_median": median, "seconds": times}


class GilHog(rummage.Policy):
    """Takes out the first removable object after 5 ms of pure Python (holding the GIL)."""

    name = "gil-hog"

    def choose(self, ctx):
        end = time.perf_counter() + 0.005
        while time.perf_counter() < end:
            pass
        for c in range(ctx.num_containers):
            if ctx.removable_objects(c):
                return rummage.Decision.remove(ctx.removable_objects(c)[0])
        return rummage.Decision.give_up("nothing left")


def sim_geom_ms(out):
    ms = []
    with open(os.path.join(out, "trials.jsonl")) as f:
        for line in f:
            record = json.loads(line)
            if record["policy"] == "sim-geom":
                ms.extend(record["timing"]["planning_ms"])
    return statistics.median(ms), len(ms)


def bench_gil(args):
    alone, beside = [], []
    for r in range(args.rounds):
        with tempfile.TemporaryDirectory() as tmp:
            # Two policies either way, so both runs interleave the same domains on both threads.
            rummage.bench.run(args.task, os.path.join(tmp, "a"), policies=["sim-geom", "sim"],
                              stop_after=4 * args.trials, threads=2, progress=False)
            rummage.bench.run(args.task, os.path.join(tmp, "b"), policies=["sim-geom", GilHog],
                              stop_after=4 * args.trials, threads=2, progress=False)
            alone.append(sim_geom_ms(os.path.join(tmp, "a"))[0])
            beside.append(sim_geom_ms(os.path.join(tmp, "b"))[0])
    a, b = statistics.median(alone), statistics.median(beside)
    print(f"gil: sim-geom median {a:.3f} ms / decision beside sim, {b:.3f} ms beside a GIL-holding Python policy "
          f"(ratio {b / a:.2f}; 1.0: not slowed)")
    return {"alone_ms": a, "beside_python_ms": b, "ratio": b / a}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("parts", nargs="*", default=["episodes", "vector", "import"],
                        choices=["episodes", "vector", "import", "gil"])
    parser.add_argument("--task", default="rummage/paper-fig4-ci-v1")
    parser.add_argument("--policy", default="sim-geom")
    parser.add_argument("--trials", type=int, default=40)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--vector-task", default="rummage/mujoco-paper-v1")
    parser.add_argument("--steps", type=int, default=10)
    parser.add_argument("--json", help="also write the numbers here")
    args = parser.parse_args()
    results = {part: globals()["bench_" + part](args) for part in args.parts}
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=2)


if __name__ == "__main__":
    main()
