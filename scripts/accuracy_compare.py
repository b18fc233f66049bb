#!/usr/bin/python3
"""Two settings of one sweep of the speed–accuracy study compared (docs/accuracy-vs-speed.md,
"More seeds of one and two layers" and "The 4-layer seeds"): per load statistic, the difference of
the means with its Welch 95 % interval and two-sided p, and the F test of the per-run scatter.

    /usr/bin/python3 scripts/accuracy_compare.py docs/data/accuracy layers 1 2

The settings are aggregated as scripts/accuracy_tables.py does (study.csv pooled with runs.csv);
each enters through its seed count, mean and half-width (s = h·√n / t(0.975, n−1)). Needs SciPy
(Debian: python3-scipy) for the t and F distributions.
"""
import math
import os
import sys

try:
    from scipy import stats
except ImportError:
    sys.exit("accuracy_compare.py: needs SciPy (apt-get install python3-scipy)")

from accuracy_tables import SWEEPS, STATS, merge, num
from study_common import read_csv, t975


def settings(study_dir, sweep):
    key = SWEEPS[sweep][0]
    path, runs = (os.path.join(study_dir, sweep, f) for f in ("study.csv", "runs.csv"))
    rows = read_csv(path) if os.path.exists(path) else []
    if os.path.exists(runs):
        rows, _ = merge(rows, read_csv(runs), key)
    return {r[key]: r for r in rows}


def summary(row, col):
    n, m, h = int(row["seeds"]), num(row[col]), num(row[col + "_ci95"])
    return n, m, h * math.sqrt(n) / t975(n)


def main():
    if len(sys.argv) != 5 or sys.argv[2] not in SWEEPS:
        sys.exit(__doc__)
    study_dir, sweep, a, b = sys.argv[1:]
    rows = settings(study_dir, sweep)
    for v in (a, b):
        if v not in rows:
            sys.exit("accuracy_compare.py: %s has no setting %s (it has %s)" % (sweep, v, ", ".join(rows)))
    print("| statistic | %s (seeds) | %s (seeds) | a − b (Welch 95 %%) | p | s/m a, b | F test p (one-sided, larger scatter) |" % (a, b))
    print("|---|---|---|---|---|---|---|")
    for col, name in STATS:
        (na, ma, sa), (nb, mb, sb) = summary(rows[a], col), summary(rows[b], col)
        va, vb = sa * sa / na, sb * sb / nb
        se = math.sqrt(va + vb)
        df = (va + vb) ** 2 / (va * va / (na - 1) + vb * vb / (nb - 1))
        d = ma - mb
        hw = stats.t.ppf(0.975, df) * se
        p = 2 * stats.t.sf(abs(d) / se, df)
        big, small = ((sa, na), (sb, nb)) if sa >= sb else ((sb, nb), (sa, na))
        pf = stats.f.sf((big[0] / small[0]) ** 2, big[1] - 1, small[1] - 1)
        print("| F_x %s | %.4g (%d) | %.4g (%d) | %+.4g ± %.3g (%+.1f %% ± %.1f %% of b) | %.2g | %.3f, %.3f | %.2g |" % (
            name, ma, na, mb, nb, d, hw, 100 * d / mb, 100 * hw / mb, p, sa / ma, sb / mb, pf))


if __name__ == "__main__":
    main()
