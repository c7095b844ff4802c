#!/usr/bin/env python3
"""The ESS Rummage reports (inference/mcmc_diagnostics.h: Geyer's initial monotone sequence, capped at n log10 n),
of Stan's draws: the smallest over the types, each chain's ESS summed over its chains (independent chains add).
Usage: geyer_ess.py DRAWS.csv   (columns: chain, then one column per type, as posterior_nuts.R writes them)"""
import csv
import math
import sys

import numpy as np


def geyer_ess(x):
    n = len(x)
    if n < 4:
        return float(n)
    c = x - x.mean()
    variance = c.dot(c) / n
    if not variance > 1e-300:
        return float(n)
    tau, previous = -1.0, math.inf
    lag = 0
    while lag + 1 < n:
        pair = (c[: n - lag].dot(c[lag:]) + c[: n - lag - 1].dot(c[lag + 1:])) / n / variance
        if pair <= 0.0:
            break
        pair = min(pair, previous)
        previous = pair
        tau += 2.0 * pair
        lag += 2
    return min(n / max(tau, 1.0 / math.log10(n)), n * math.log10(n))


def main(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    data = np.array(rows[1:], dtype=float)
    chains = sorted(set(data[:, 0]))
    per_type = []
    for t in range(1, data.shape[1]):
        per_type.append(sum(geyer_ess(data[data[:, 0] == k, t]) for k in chains))
    print(f"{min(per_type):.1f} {len(data)}")


if __name__ == "__main__":
    main(sys.argv[1])
