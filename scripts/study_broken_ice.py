#!/usr/bin/python3
"""Tables and figures of study 1 (scripts/study_broken_ice.sh, docs/studies/broken_ice_model_test.md).

    /usr/bin/python3 scripts/study_broken_ice.py STUDY_DIR [--figures docs/studies/figures]

Reads STUDY_DIR/{rigid,flexible,friction_*}/runs.csv and the runs' history.h5, whose statistics it
takes from `brash stats --json` (docs/design/PHYSICS.md §4: mean = mean of the load peaks, significant =
mean of their highest third, maximum, time mean, peaks per minute); prints markdown tables (per
velocity: each statistic's mean over seeds ± the 95 % Student-t half-width; the measured model-test
loads of docs/design/VERIFICATION.md beside them; the load–velocity exponent from a least-squares fit
of ln F on ln v over all runs) and writes PNG figures.
"""
import argparse
import glob
import math
import os

import h5py
import matplotlib
import numpy as np

from study_common import brash_stats, mean_ci, read_csv as read, save_log_x

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# docs/design/VERIFICATION.md: measured mean / significant / maximum ice load of the model test, N.
MEASURED = {0.05: (160.0, 360.0, 640.0), 0.125: (1290.0, 2170.0, 3950.0)}
STATS = [("mean", "mean"), ("significant", "significant"), ("maximum", "maximum")]


def speed(row):
    return float(row["water.current"].strip("[]").split(",")[0]) if "water.current" in row and row["water.current"] else None


def fmt(m, ci):
    return f"{m:.4g}" if math.isnan(ci) else f"{m:.4g} ± {ci:.2g}"


def run_dirs(study, name):
    return sorted(glob.glob(os.path.join(study, name, "runs", "*")))


def with_stats(rows, dirs):
    """(runs.csv row, run dir, F_x statistics of brash stats) per run."""
    return [(r, d, brash_stats(d)["x"]) for r, d in zip(rows, dirs)]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("study")
    ap.add_argument("--figures", default="docs/studies/figures")
    a = ap.parse_args()
    os.makedirs(a.figures, exist_ok=True)
    rigid = with_stats(read(os.path.join(a.study, "rigid", "runs.csv")), run_dirs(a.study, "rigid"))
    by_v = {}
    for r, d, st in rigid:
        by_v.setdefault(speed(r), []).append((r, d, st))

    print("### Rigid cylinder: F_x per velocity (N)\n")
    print("| v (m/s) | runs | load peaks per minute | mean | significant | maximum | time mean | measured mean / sig. / max | wall per run (s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for v in sorted(by_v):
        rows = by_v[v]
        cells = [fmt(*mean_ci([st[c] for _, _, st in rows])) for c, _ in STATS + [("time_mean", "")]]
        per_min = fmt(*mean_ci([st["peaks_per_minute"] for _, _, st in rows]))
        meas = " / ".join(f"{x:.0f}" for x in MEASURED[v]) if v in MEASURED else "withheld (blind case)"
        wall = np.mean([float(r["wall_time"]) for r, _, _ in rows])
        print(f"| {v} | {len(rows)} | {per_min} | " + " | ".join(cells) + f" | {meas} | {wall:.0f} |")

    print("\n### Load–velocity exponent n (F ∝ vⁿ, least squares over all rigid runs)\n")
    print("| statistic | n (this study) | n (measured, 0.05 → 0.125 m/s) |")
    print("|---|---|---|")
    for c, label in STATS:
        vs = np.array([speed(r) for r, _, _ in rigid])
        fs = np.array([st[c] for _, _, st in rigid])
        ok = fs > 0
        n = np.polyfit(np.log(vs[ok]), np.log(fs[ok]), 1)[0] if ok.sum() >= 2 else float("nan")
        k = [s for s, _ in STATS].index(c)
        nm = math.log(MEASURED[0.125][k] / MEASURED[0.05][k]) / math.log(0.125 / 0.05)
        print(f"| {label} | {n:.2f} | {nm:.2f} |")

    flex_path = os.path.join(a.study, "flexible", "runs.csv")
    if os.path.exists(flex_path):
        print("\n### Flexible (modal) against rigid, seed 1 (the same initial ice), F_x (N)\n")
        print("| v (m/s) | model | mean | significant | maximum | wall (s) |")
        print("|---|---|---|---|---|---|")
        flex = with_stats(read(flex_path), run_dirs(a.study, "flexible"))
        for f, _, fst in flex:
            v = speed(f)
            rr = [(r, st) for r, _, st in by_v.get(v, []) if r["seed"] == f["seed"]]
            for label, (r, st) in (("rigid", rr[0] if rr else (None, None)), ("modal", (f, fst))):
                if r is None:
                    continue
                print(f"| {v} | {label} | " + " | ".join(f"{st[c]:.4g}" for c, _ in STATS) + f" | {float(r['wall_time']):.0f} |")

    fr = sorted(glob.glob(os.path.join(a.study, "friction_*", "runs.csv")))
    if fr:
        print("\n### Friction sensitivity at 0.125 m/s, seed 1, F_x (N)\n")
        print("| friction | mean | significant | maximum |")
        print("|---|---|---|---|")
        rows = [(0.3, [st for r, _, st in by_v.get(0.125, []) if r["seed"] == "1"])]
        for p in fr:
            runs = with_stats(read(p), sorted(glob.glob(os.path.join(os.path.dirname(p), "runs", "*"))))
            rows.append((float(os.path.basename(os.path.dirname(p)).split("_")[1]), [st for _, _, st in runs]))
        for mu, sts in sorted(rows, key=lambda x: x[0]):
            if sts:
                print(f"| {mu} | " + " | ".join(f"{sts[0][c]:.4g}" for c, _ in STATS) + " |")

    # Time histories: seed 1 of each velocity, rigid (and modal where run).
    vs = sorted(by_v)
    fig, axes = plt.subplots(len(vs), 1, figsize=(9, 2.6 * len(vs)), sharex=True)
    axes = np.atleast_1d(axes)
    flex_dirs = dict()
    if os.path.exists(flex_path):
        for f, d, _ in flex:
            flex_dirs[speed(f)] = d
    for ax, v in zip(axes, vs):
        for label, d, style in (("rigid", by_v[v][0][1], "-"), ("modal", flex_dirs.get(v), "-")):
            if d is None:
                continue
            with h5py.File(os.path.join(d, "history.h5"), "r") as h:
                ax.plot(h["/time"][:], h["/ice_load/force"][:, 0] / 1e3, style, lw=0.6, label=label, alpha=0.85)
        if v in MEASURED:
            for val, ls in zip(MEASURED[v], (":", "--", "-.")):
                ax.axhline(val / 1e3, color="k", ls=ls, lw=0.8)
        ax.set_ylabel("F_x (kN)")
        ax.set_title(f"v = {v} m/s (black: measured mean, significant, maximum)", fontsize=9)
        ax.legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.figures, "broken_ice_histories.png"), dpi=120)

    # Statistics against velocity, log–log, with the measured points.
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for k, ((c, label), mk) in enumerate(zip(STATS, ("o", "s", "^"))):
        xs = np.array([speed(r) for r, _, _ in rigid])
        ys = np.array([st[c] for _, _, st in rigid])
        ax.plot(xs[ys > 0], ys[ys > 0], mk, mfc="none", color=f"C{k}", label=f"{label} (runs)")
        mv = sorted(MEASURED)
        ax.plot(mv, [MEASURED[v][k] for v in mv], mk, color=f"C{k}", ms=9, label=f"{label} (measured)")
    ax.set_yscale("log")
    save_log_x(fig, ax, "current speed v (m/s)", "F_x (N)", os.path.join(a.figures, "broken_ice_load_velocity.png"), 7)


if __name__ == "__main__":
    main()
