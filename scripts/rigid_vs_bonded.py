#!/usr/bin/python3
"""Rigid floes against bonded floes whose bonds cannot break (scripts/rigid_vs_bonded.sh).

    /usr/bin/python3 scripts/rigid_vs_bonded.py STUDY_DIR

Reads STUDY_DIR/runs.csv (a `brash study --vary ice.0.floes=...`) and each run's history through
`brash stats --json` (docs/design/PHYSICS.md §4); prints a markdown table: per statistic of F_x the
mean over the seeds ± its 95 % Student-t half-width for each model, and the difference rigid − bonded
± its Welch 95 % half-width (Welch–Satterthwaite degrees of freedom), then the wall time per run and
the speed-up.
"""
import argparse
import glob
import math
import os

from study_common import brash_stats, mean_ci, read_csv, t975

STATS = [("mean", "mean of peaks"), ("significant", "significant"), ("maximum", "maximum"),
         ("time_mean", "time mean"), ("peaks_per_minute", "load peaks per minute")]


def welch(a, b):
    """Difference of means b − a and its 95 % half-width (Welch)."""
    na, nb = len(a), len(b)
    ma, mb = sum(a) / na, sum(b) / nb
    va = sum((x - ma) ** 2 for x in a) / (na - 1)
    vb = sum((x - mb) ** 2 for x in b) / (nb - 1)
    se2 = va / na + vb / nb
    df = se2 ** 2 / ((va / na) ** 2 / (na - 1) + (vb / nb) ** 2 / (nb - 1)) if se2 > 0 else na + nb - 2
    return mb - ma, t975(int(math.floor(df)) + 1) * math.sqrt(se2)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("study")
    a = ap.parse_args()
    rows = read_csv(os.path.join(a.study, "runs.csv"))
    dirs = sorted(glob.glob(os.path.join(a.study, "runs", "*")))
    groups = {}
    for r, d in zip(rows, dirs):
        groups.setdefault(r["ice.0.floes"].strip('"'), []).append((r, brash_stats(d)["x"]))
    bonded, rigid = groups["bonded"], groups["rigid"]
    print(f"| F_x statistic | bonded ({len(bonded)} seeds) | rigid ({len(rigid)} seeds) | rigid − bonded (Welch 95 %) | within |")
    print("|---|---|---|---|---|")
    for key, label in STATS:
        xb = [s[key] for _, s in bonded]
        xr = [s[key] for _, s in rigid]
        (mb, hb), (mr, hr) = mean_ci(xb), mean_ci(xr)
        d, h = welch(xb, xr)
        print(f"| {label} | {mb:.4g} ± {hb:.2g} | {mr:.4g} ± {hr:.2g} | {d:+.3g} ± {h:.2g} | "
              f"{'yes' if abs(d) <= h else 'no'} |")
    wb = [float(r["wall_time"]) for r, _ in bonded]
    wr = [float(r["wall_time"]) for r, _ in rigid]
    sb = [float(r["steps"]) for r, _ in bonded]
    sr = [float(r["steps"]) for r, _ in rigid]
    print(f"\nWall time per run (one thread): bonded {sum(wb) / len(wb):.0f} s, rigid {sum(wr) / len(wr):.0f} s: "
          f"{(sum(wb) / len(wb)) / (sum(wr) / len(wr)):.1f}× faster; DEM steps {sum(sb) / len(sb):.0f} against "
          f"{sum(sr) / len(sr):.0f}.")


if __name__ == "__main__":
    main()
