#!/usr/bin/python3
"""How many seeds a statistic needs: the seed-to-seed scatter of the speed–accuracy study.

    /usr/bin/python3 scripts/accuracy_seeds.py STUDY_DIR/<sweep>/runs.csv [--within 0.05]

Pools the seed-to-seed variance within each setting of a sweep (the settings are taken as equally
scattered, which the sweep's tables check: no setting differs beyond the intervals), and prints, per
statistic of F_x, the pooled relative standard deviation s/m of one run and the number of runs
n = (z·s/(δ·m))² (z = 1.96) whose mean has a 95 % half-width of δ (default 5 %) of the mean.
"""
import argparse
import math

from study_common import read_csv


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs_csv")
    ap.add_argument("--within", type=float, default=0.05)
    a = ap.parse_args()
    runs = read_csv(a.runs_csv)
    groups = {}
    for r in runs:
        groups.setdefault(r["setting"], []).append(r)
    print("| statistic | settings | runs | pooled s/m of one run | runs for ±%.0f %% (95 %%) |" % (100 * a.within))
    print("|---|---|---|---|---|")
    # The statistics of docs/design/PHYSICS.md §4 as brash writes them now; runs.csv files of the
    # earlier definition (docs/data/accuracy) carry the time mean and the up-crossing significant load.
    stats = [("Fx_mean", "mean of peaks"), ("Fx_significant", "significant"), ("Fx_max", "maximum"),
             ("Fx_time_mean", "time mean"), ("Fx_significant_upcrossing", "significant (up-crossing)")]
    for col, name in [s for s in stats if runs and s[0] in runs[0]]:
        ss, dof, rel = 0.0, 0, []
        for rs in groups.values():
            x = [float(r[col]) for r in rs]
            if len(x) < 2:
                continue
            m = sum(x) / len(x)
            ss += sum((v - m) ** 2 / (m * m) for v in x)  # relative to the setting's own mean
            dof += len(x) - 1
            rel.append(m)
        if dof == 0:
            continue
        s_rel = math.sqrt(ss / dof)
        n = (1.96 * s_rel / a.within) ** 2
        print("| %s | %d | %d | %.3f | %d |" % (name, len(rel), len(runs), s_rel, math.ceil(n)))


if __name__ == "__main__":
    main()
