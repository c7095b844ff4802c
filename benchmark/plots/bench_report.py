# Benchmark figures for the object-search suite: Fig. 4 (cumulative items moved per policy, one figure per
# target; with a robot that moves, the same over its seconds as seconds_<target>), Fig. 5 (manipulation footprint of one domain) and reliability diagrams of the predicted
# P(target in container) and P(the one target is in container), plus calibration.json beside them.
#
# Usage: python3 bench_report.py TRIALS_JSONL CONTEXT_JSON OUT_DIR
# The C++ runner pipes this file into `python3 - args...`, so nothing here may depend on __file__.
# Only the standard library, numpy and matplotlib (Debian 12: matplotlib 3.6, numpy 1.24) are used.
import json
import os
import re
import sys
import tempfile
from dataclasses import dataclass, field

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Patch, Rectangle  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

# Fixed SVG element ids (and no date, see save_figure): the same trials give byte-identical figures.
matplotlib.rcParams["svg.hashsalt"] = "rummage-bench-report"

PROG = "bench_report.py"
DPI = 120
BOOTSTRAP_RESAMPLES = 10
CALIBRATION_BINS = 10
# The paper's colours for its three strategies; every other policy takes the next unused tab10 colour.
PAPER_COLOURS = {"systematic": "red", "sim": "blue", "sim-geom": "black"}
# tab10 without blue and red, which would be confused with the paper's Sim and Systematic lines.
OTHER_COLOURS = ["tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink", "tab:gray", "tab:olive",
                 "tab:cyan"]
FOOTPRINT_POLICIES = ("systematic", "sim", "sim-geom")
LABEL_TO_NAME = {}  # suite label -> registry name, filled by load_context
# The trial record this script reads (benchmark/runner/trial_record.h, docs/formats.md "Trial records") and the
# fields it uses; a record of another schema is an error, not a guess.
SCHEMA_VERSION = 6
RECORD_FIELDS = ("trial", "policy", "policy_label", "target", "domain", "found", "items_moved", "removals",
                 "calibration", "motion_s")


class ReportError(Exception):
    """An input problem reported as one line on stderr with a non-zero exit."""


def warn(message):
    print(f"{PROG}: warning: {message}", file=sys.stderr)


# ----------------------------------------------------------------------------------------------- input


@dataclass
class Trial:
    policy: str
    target: str
    domain: int
    found: bool
    items_moved: int
    removals: list = field(default_factory=list)  # [(container id, type name)] in removal order
    calib_p: list = field(default_factory=list)
    calib_p_one: list = field(default_factory=list)
    calib_p_task: list = field(default_factory=list)
    calib_in: list = field(default_factory=list)
    motion_s: float = 0.0  # seconds the robot moved (0 where it does not move)


def check_schema(version, where):
    if version != SCHEMA_VERSION:
        raise ReportError(f"{where}: trial record schema {version!r}, this script reads {SCHEMA_VERSION}")


def parse_trial(obj, where):
    """Turns one decoded JSON line into a Trial; raises ReportError for another schema, KeyError/TypeError/ValueError
    when malformed."""
    check_schema(obj.get("schema_version"), where)
    missing = [f for f in RECORD_FIELDS if f not in obj]
    if missing:
        raise KeyError(", ".join(missing))
    removals = [(int(r["container"]), str(r["type"])) for r in obj["removals"]]
    calibration = obj["calibration"]
    p = [float(v) for v in calibration["p"]]
    p_one = [float(v) for v in calibration["p_one"]]
    p_task = [float(v) for v in calibration["p_task"]]
    hit = [int(v) for v in calibration["in"]]
    if not len(p) == len(p_one) == len(p_task) == len(hit):
        warn(f"calibration p/p_one/p_task/in lengths differ ({len(p)}, {len(p_one)}, {len(p_task)}, {len(hit)}); "
             "using the common prefix")
        n = min(len(p), len(p_one), len(p_task), len(hit))
        p, p_one, p_task, hit = p[:n], p_one[:n], p_task[:n], hit[:n]
    # Policies are told apart by their suite label (one registry name may appear with several parameter sets).
    return Trial(policy=str(obj["policy_label"]), target=str(obj["target"]), domain=int(obj["domain"]),
                 found=bool(obj["found"]), items_moved=int(obj["items_moved"]), removals=removals,
                 calib_p=p, calib_p_one=p_one, calib_p_task=p_task, calib_in=hit,
                 motion_s=float(obj["motion_s"]))


def load_trials(path):
    """Reads the JSONL trial log. A last line that fails to parse is a run still being written (or killed
    mid-write) and is dropped silently; a bad line elsewhere is reported and skipped."""
    try:
        with open(path, encoding="utf-8") as f:
            lines = f.read().split("\n")
    except OSError as e:
        raise ReportError(f"cannot read {path}: {e.strerror}") from e
    while lines and not lines[-1].strip():
        lines.pop()
    trials = []
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            trials.append(parse_trial(json.loads(line), f"{path}:{number}"))
        except (ValueError, KeyError, TypeError, AttributeError) as e:
            if number != len(lines):
                warn(f"{path}:{number}: skipping unparseable trial ({e.__class__.__name__}: {e})")
    if not trials:
        raise ReportError(f"no trials in {path}")
    return trials


def load_context(path):
    try:
        with open(path, encoding="utf-8") as f:
            context = json.load(f)
        check_schema(context.get("record_schema_version"), path)
        suite = context["suite"]
        # Labels are optional in suites: a target's defaults to its type, a policy's to its name.
        targets = [(str(t["type"]), str(t.get("label") or t["type"])) for t in suite["targets"]]
        policies = [(str(p.get("label") or p["name"]), str(p.get("label") or p["name"])) for p in suite["policies"]]
        # Trials are keyed by label; the paper's colours and Fig. 5's choice go by registry name.
        LABEL_TO_NAME.update({str(p.get("label") or p["name"]): str(p["name"]) for p in suite["policies"]})
        containers = [str(c) for c in context.get("containers") or []]
    except OSError as e:
        raise ReportError(f"cannot read {path}: {e.strerror}") from e
    except (ValueError, KeyError, TypeError) as e:
        raise ReportError(f"bad context {path}: {e.__class__.__name__}: {e}") from e
    return targets, policies, containers


def complete_policies(policies, trials):
    """Suite order first (fixes legend order and colours); policies only seen in the trials go last."""
    known = {name for name, _ in policies}
    extra = []
    for t in trials:
        if t.policy not in known:
            known.add(t.policy)
            extra.append((t.policy, t.policy))
    if extra:
        warn("policies not in the suite: " + ", ".join(name for name, _ in extra))
    return policies + extra


def policy_colours(policies):
    colours, others = {}, iter(OTHER_COLOURS * (1 + len(policies) // len(OTHER_COLOURS)))
    for name, _ in policies:
        colours[name] = PAPER_COLOURS.get(LABEL_TO_NAME.get(name, name)) or next(others)
    return colours


# ----------------------------------------------------------------------------------------------- output


def current_umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


def atomic_write(out_dir, final_name, write):
    """Calls write(tmp_path) on a temporary file in out_dir, then renames it onto final_name, so a crash
    never leaves a half-written file under the final name."""
    fd, tmp = tempfile.mkstemp(dir=out_dir, prefix="." + final_name + ".", suffix=".tmp")
    os.close(fd)
    os.chmod(tmp, 0o666 & ~current_umask())  # mkstemp makes 0600; the result should look like any other file
    try:
        write(tmp)
        os.replace(tmp, os.path.join(out_dir, final_name))
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def save_figure(fig, out_dir, stem, tight=False):
    extra = {"bbox_inches": "tight"} if tight else {}
    for fmt in ("png", "svg"):
        meta = {"Date": None} if fmt == "svg" else {}
        atomic_write(out_dir, f"{stem}.{fmt}",
                     lambda tmp: fig.savefig(tmp, format=fmt, dpi=DPI, metadata=meta, **extra))
    plt.close(fig)


def save_json(out_dir, name, data):
    def write(tmp):
        with open(tmp, "w", encoding="utf-8") as f:
            json.dump(data, f, indent=2, allow_nan=False)
            f.write("\n")

    atomic_write(out_dir, name, write)


def file_stem(text):
    """Target labels become part of file names; keep them to safe characters."""
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", text).strip("_") or "target"


def note_empty(ax, message):
    ax.text(0.5, 0.5, message, transform=ax.transAxes, ha="center", va="center", color="0.4")


# ----------------------------------------------------------------------------------------------- Fig. 4


def found_within(moved, found, ks):
    """Percentage of trials that found the target with at most k items moved (or seconds), for each k in ks.
    Trials that never found it stay in the denominator."""
    hits = np.sort(moved[found])
    return 100.0 * np.searchsorted(hits, ks, side="right") / len(moved)


def plot_found_within(trials, target_type, target_label, policies, colours, out_dir, value, xlabel, stem, integer):
    """Cumulative % of trials found within x of value(trial) per policy, with bootstrap resamples dashed."""
    of_target = [t for t in trials if t.target == target_type]
    found_values = [value(t) for t in of_target if t.found]
    top = max(found_values, default=0)
    # k = 0..max (seconds: 0 and every value reached) plus one more step, so the last level is visible as a segment.
    # A resample's values are among these, so its steps fall on them too.
    if integer:
        ks = np.arange(0, top + 2)
    else:
        ks = np.concatenate(([0.0], np.unique(found_values), [max(top, 1.0) * 1.05]))
    rng = np.random.default_rng(seed=0)  # one generator per figure: each figure is reproducible alone
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    for name, label in policies:
        mine = [t for t in of_target if t.policy == name]
        if not mine:
            continue
        moved = np.array([value(t) for t in mine])
        found = np.array([t.found for t in mine], dtype=bool)
        # Bootstrap lines first so the solid line is drawn on top of its own spread.
        for _ in range(BOOTSTRAP_RESAMPLES):
            pick = rng.integers(0, len(mine), size=len(mine))
            ax.step(ks, found_within(moved[pick], found[pick], ks), where="post", color=colours[name],
                    linestyle="--", linewidth=0.7, alpha=0.5, clip_on=False)
        # Unclipped and above the spines: a policy sitting at exactly 0 % or 100 % stays visible.
        ax.step(ks, found_within(moved, found, ks), where="post", color=colours[name], linewidth=1.8,
                label=f"{label} (n={len(mine)})", clip_on=False, zorder=3)
    if not of_target:
        note_empty(ax, f"no trials for target {target_type}")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("% of trials with target found")
    ax.set_title(f"Searching for a {target_label} object ({target_type})")
    ax.set_ylim(0, 100)
    ax.set_xlim(0, ks[-1])
    if integer:
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.grid(alpha=0.3)
    if of_target:
        ax.legend(loc="best", fontsize=8, framealpha=0.9)  # usually lower right, where a CDF is empty
    fig.tight_layout()
    save_figure(fig, out_dir, f"{stem}_{file_stem(target_label)}")


def plot_fig4(trials, target_type, target_label, policies, colours, out_dir):
    plot_found_within(trials, target_type, target_label, policies, colours, out_dir, lambda t: t.items_moved,
                      "items moved", "fig4", integer=True)


def plot_seconds(trials, target_type, target_label, policies, colours, out_dir):
    """The robot's time to find the target (a world whose robot moves: the pr2-arm removals)."""
    plot_found_within(trials, target_type, target_label, policies, colours, out_dir, lambda t: t.motion_s,
                      "robot seconds moved", "seconds", integer=False)


# ----------------------------------------------------------------------------------------------- Fig. 5


def first_trial_by_domain(trials, target_type):
    """{policy: {domain: trial}}; if a domain was run more than once, the first trial in the log is used."""
    table = {}
    for t in trials:
        if t.target == target_type:
            table.setdefault(t.policy, {}).setdefault(t.domain, t)
    return table


def shows_ordering(table, domain):
    """True when, on this domain, the paper's strategies present in the data all found the target and
    moved items in the order Sim+Geom <= Sim <= Systematic with at least one strict step (Fig. 5's story)."""
    label_of = {}
    for label in table:
        label_of.setdefault(LABEL_TO_NAME.get(label, label), label)
    present = [label_of[p] for p in reversed(FOOTPRINT_POLICIES) if p in label_of]  # sim-geom, sim, systematic
    runs = [table[p].get(domain) for p in present]
    if len(runs) < 2 or any(r is None or not r.found for r in runs):
        return False
    moved = [r.items_moved for r in runs]
    return all(a <= b for a, b in zip(moved, moved[1:])) and any(a < b for a, b in zip(moved, moved[1:]))


def choose_footprint_domain(table):
    domains = sorted({d for by_domain in table.values() for d in by_domain})
    if not domains:
        return None, False
    for d in domains:
        if shows_ordering(table, d):
            return d, True
    return domains[0], False


def container_palette(containers, removals):
    """A fixed colour per container id, so the same container keeps its colour across runs."""
    count = max([len(containers)] + [c + 1 for c, _ in removals])
    cmap = plt.get_cmap("tab10" if count <= 10 else "tab20")
    return lambda cid: cmap(cid % cmap.N)


def container_name(containers, cid):
    return containers[cid] if 0 <= cid < len(containers) else f"container {cid}"


def plot_fig5(trials, target_type, target_label, policies, containers, out_dir):
    table = first_trial_by_domain(trials, target_type)
    domain, typical = choose_footprint_domain(table)
    rows = [(label, table[name][domain]) for name, label in policies
            if domain is not None and domain in table.get(name, {})]
    longest = max([len(t.removals) for _, t in rows], default=0)
    fig, ax = plt.subplots(figsize=(min(max(6.0, 2.5 + 0.3 * longest), 18.0), max(2.6, 1.2 + 0.5 * len(rows))))
    colour_of = container_palette(containers, [r for _, t in rows for r in t.removals])
    used = []
    for row, (label, trial) in enumerate(rows):
        for i, (cid, _) in enumerate(trial.removals):
            ax.add_patch(Rectangle((i + 0.05, row - 0.4), 0.9, 0.8, facecolor=colour_of(cid), edgecolor="white"))
            if cid not in used:
                used.append(cid)
        outcome = f"{trial.items_moved} moved" + ("" if trial.found else ", not found")
        ax.text(len(trial.removals) + 0.3, row, outcome, va="center", fontsize=8)
    ax.set_yticks(range(len(rows)), [label for label, _ in rows])
    ax.set_ylim(len(rows) - 0.5, -0.5)  # first policy on top, as in the paper
    ax.set_xlim(0, longest + max(4, 0.15 * longest))  # room for the "n moved" note
    ax.set_xlabel("items removed, in order")
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.tick_params(axis="y", length=0)
    for side in ("top", "right", "left"):
        ax.spines[side].set_visible(False)
    which = "typical run" if typical else "first domain"
    title = f"Manipulation footprint, {target_label} object ({target_type})"
    ax.set_title(title + (f", domain {domain} ({which})" if domain is not None else ""))
    if not rows:
        note_empty(ax, f"no trials for target {target_type}")
    if used:
        handles = [Patch(facecolor=colour_of(c), label=container_name(containers, c)) for c in sorted(used)]
        ax.legend(handles=handles, title="container", loc="center left", bbox_to_anchor=(1.01, 0.5),
                  fontsize=8, title_fontsize=8, ncol=1 if len(handles) <= 2 * max(len(rows), 2) else 2)
    fig.tight_layout()
    save_figure(fig, out_dir, "fig5_footprint", tight=True)


# ----------------------------------------------------------------------------------------------- calibration


def calibration_pairs(trials, policy, which="calib_p"):
    """All (p, in) pairs of a policy pooled over targets, p from the field `which` (calib_p: P(target in c);
    calib_p_one: P(the one target is in c)); non-finite predictions are dropped."""
    p = np.array([v for t in trials if t.policy == policy for v in getattr(t, which)], dtype=float)
    hit = np.array([v for t in trials if t.policy == policy for v in t.calib_in], dtype=float)
    keep = np.isfinite(p)
    if not keep.all():
        warn(f"{policy}: dropping {int((~keep).sum())} non-finite calibration predictions")
    return p[keep], hit[keep]


def calibration_summary(p, hit):
    """Ten equal-width bins on [0, 1] (p = 1 falls in the last one); ECE weights each bin's
    |mean prediction - observed frequency| by its share of the pairs. Empty bins get null mean/freq."""
    index = np.clip(np.floor(p * CALIBRATION_BINS).astype(int), 0, CALIBRATION_BINS - 1)
    bins, ece = [], 0.0
    for b in range(CALIBRATION_BINS):
        sel = index == b
        n = int(sel.sum())
        mean_p = float(p[sel].mean()) if n else None
        freq = float(hit[sel].mean()) if n else None
        if n:
            ece += n / len(p) * abs(mean_p - freq)
        bins.append({"lo": b / CALIBRATION_BINS, "hi": (b + 1) / CALIBRATION_BINS, "n": n, "mean_p": mean_p,
                     "freq": freq})
    return {"ece": ece, "pairs": int(len(p)), "bins": bins}


# What each reliability diagram shows: the trial field, the figure's name, and the prediction's words.
BELIEFS = (("calib_p", "reliability", "p_target", "P(target in container)"),
           ("calib_p_one", "reliability_one", "p_the_one", "P(the one target is in container)"),
           ("calib_p_task", "reliability_task", "p_given_some_target", "P(target in container | some container hides one)"))


def plot_reliability(summaries, policies, colours, out_dir, stem="reliability", what="P(target in container)"):
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6.0, 6.4), sharex=True,
                                      gridspec_kw={"height_ratios": [3, 1]})
    top.plot([0, 1], [0, 1], color="0.5", linestyle=":", linewidth=1, label="perfectly calibrated")
    edges = np.linspace(0, 1, CALIBRATION_BINS + 1)
    labels = dict(policies)
    for name, _ in policies:
        if name not in summaries:
            continue
        s = summaries[name]
        filled = [b for b in s["bins"] if b["n"]]
        top.plot([b["mean_p"] for b in filled], [b["freq"] for b in filled], marker="o", markersize=4,
                 color=colours[name], label=f"{labels[name]} (ECE={s['ece']:.3f})")
        # Empty bins are left out: log scale cannot show zero, and the gap itself says "no predictions".
        counts = np.array([b["n"] for b in s["bins"]], dtype=float)
        counts[counts == 0] = np.nan
        bottom.stairs(counts, edges, color=colours[name], linewidth=1.2)
    if not summaries:
        note_empty(top, "no calibration pairs in the trials")
    top.set_xlim(0, 1)
    top.set_ylim(0, 1)
    top.set_ylabel("observed frequency (target in container)")
    top.set_title(f"Reliability of predicted {what}, all targets")
    top.grid(alpha=0.3)
    top.legend(loc="best", fontsize=8, framealpha=0.9)
    bottom.set_yscale("log")
    bottom.set_ylabel("predictions")
    bottom.set_xlabel("predicted probability")
    bottom.set_xticks(edges)
    bottom.grid(alpha=0.3)
    fig.tight_layout()
    save_figure(fig, out_dir, stem)


# ----------------------------------------------------------------------------------------------- main


def plot_learning(out_dir):
    """learning_curve.png from the report's learning_curve.json (a learning suite's only): items moved against
    the domains searched, one panel per target, each policy's mean over sequences with their range as a band."""
    path = os.path.join(out_dir, "learning_curve.json")
    if not os.path.exists(path):
        return
    try:
        with open(path, encoding="utf-8") as f:
            learning = json.load(f)
        curves = learning["curves"]
        bin_width = int(learning["bin"])
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise ReportError(f"{path}: not a learning curve ({e})") from e
    targets = sorted({t for per_target in curves.values() for t in per_target})
    fig, axes = plt.subplots(1, max(1, len(targets)), figsize=(5.0 * max(1, len(targets)), 3.6), squeeze=False)
    for ax, target in zip(axes[0], targets):
        for label, per_target in curves.items():
            points = per_target.get(target, [])
            if not points:
                continue
            x = [pt["from"] + bin_width / 2.0 for pt in points]
            colour = f"C{list(curves).index(label) % 10}"  # several may share a registry name: one colour each
            ax.plot(x, [pt["mean"] for pt in points], label=label, color=colour)
            ax.fill_between(x, [pt["low"] for pt in points], [pt["high"] for pt in points], color=colour, alpha=0.15,
                            linewidth=0)
        ax.set_title(f"target: {target}")
        ax.set_xlabel("domains searched in the sequence")
        ax.set_ylabel("items moved (mean over sequences)")
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=8)
    save_figure(fig, out_dir, "learning_curve", tight=True)


def main(argv):
    if len(argv) != 4:
        raise ReportError("usage: bench_report.py TRIALS_JSONL CONTEXT_JSON OUT_DIR")
    trials_path, context_path, out_dir = argv[1:]
    targets, policies, containers = load_context(context_path)
    trials = load_trials(trials_path)
    policies = complete_policies(policies, trials)
    colours = policy_colours(policies)
    try:
        os.makedirs(out_dir, exist_ok=True)
    except OSError as e:
        raise ReportError(f"cannot create {out_dir}: {e.strerror}") from e
    known_targets = {t for t, _ in targets}
    stray = sorted({t.target for t in trials} - known_targets)
    if stray:
        warn("trials for targets not in the suite are ignored: " + ", ".join(stray))
    moving_robot = any(t.motion_s > 0 for t in trials)
    for target_type, target_label in targets:
        plot_fig4(trials, target_type, target_label, policies, colours, out_dir)
        if moving_robot:
            plot_seconds(trials, target_type, target_label, policies, colours, out_dir)
    if targets:
        plot_fig5(trials, *targets[-1], policies, containers, out_dir)
    calibration = {}
    for which, stem, key, what in BELIEFS:
        summaries = {}
        for name, _ in policies:
            p, hit = calibration_pairs(trials, name, which)
            if len(p):
                summaries[name] = calibration_summary(p, hit)
        plot_reliability(summaries, policies, colours, out_dir, stem, what)
        calibration[key] = summaries
    save_json(out_dir, "calibration.json", calibration)
    plot_learning(out_dir)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv))
    except ReportError as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        sys.exit(1)
