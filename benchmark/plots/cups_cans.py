# Fig. 2 of the paper from the cups-cans demo CSV: theta (dashed) and P(type in c) (solid), cup red, can black,
# one panel per prior strength. Usage: python3 cups_cans.py input.csv output.png [output.svg]
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rows = list(csv.DictReader(open(sys.argv[1])))
priors = []
for r in rows:
    if r["prior"] not in priors:
        priors.append(r["prior"])
fig, axes = plt.subplots(1, len(priors), figsize=(4.2 * len(priors), 3.6), sharey=True)
if len(priors) == 1:
    axes = [axes]
for ax, prior in zip(axes, priors):
    sel = [r for r in rows if r["prior"] == prior]
    x = [int(r["revealed_cups"]) for r in sel]
    n = sel[0]["training_containers"]
    ax.plot(x, [float(r["p_cup"]) for r in sel], "r-", label="P(cup in c)")
    ax.plot(x, [float(r["theta_cup"]) for r in sel], "r--", label="θ cup")
    ax.plot(x, [float(r["p_can"]) for r in sel], "k-", label="P(can in c)")
    ax.plot(x, [float(r["theta_can"]) for r in sel], "k--", label="θ can")
    ax.set_title(f"{prior} prior ({n} training containers)")
    ax.set_xlabel("cups revealed")
    ax.set_ylim(-0.02, 1.02)
    ax.grid(alpha=0.3)
axes[0].set_ylabel("probability")
axes[-1].legend(loc="center right", fontsize=8)
fig.tight_layout()
for out in sys.argv[2:]:
    base, ext = os.path.splitext(out)
    tmp = base + ".tmp" + ext
    fig.savefig(tmp, dpi=120)
    os.replace(tmp, out)
