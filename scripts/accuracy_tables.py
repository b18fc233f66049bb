#!/usr/bin/python3
"""Tables and figures of the speed–accuracy study (scripts/accuracy_study.sh).

    /usr/bin/python3 scripts/accuracy_tables.py STUDY_DIR [--figures docs/figures] [--update docs/accuracy-vs-speed.md]

Reads STUDY_DIR/<sweep>/study.csv (and runs.csv: the settings it adds, seeds it adds to a
setting, or a setting with more seeds: merge)
and prints, per sweep, a markdown table: each setting's mean, significant and maximum ice load
F_x with the 95 % half-widths over the seeds, its difference from the finest setting (marked as a
difference only where it exceeds the two intervals combined, sqrt(ci_a² + ci_b²)), wall time and
particle-steps per second (means over the runs that recorded them, the count marked where some did
not); and writes load-against-cost PNGs. With --update, each table also
replaces the table under the same `### ` heading between the page's `<!-- tables -->` markers
(the text between the tables is kept; a sweep whose heading is not there is reported, not added).
"""
import argparse
import math
import os

import matplotlib

from study_common import mean_ci, read_csv as read, t975

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# sweep: (varied column, finest value, label)
SWEEPS = {
    "layers": ("ice.0.layers", "max", "layers through the thickness"),
    "dt_safety": ("run.dt_safety", "min", "run.dt_safety"),
    "model": ("structure.model", ('"shell"', '"modal"'), "structure model"),
    "substeps": ("structure.substeps", "min", "DEM steps per structure step"),
    "domain": ("ice.0.region.x", None, "domain"),
}
# These sweeps ran before the revised statistics of docs/design/PHYSICS.md §4: their columns are the
# time mean (unchanged by the revision), the significant load of that time (the highest third of the
# maxima between up-crossings of the time mean) and the maximum (unchanged).
STATS = [("Fx_time_mean", "time mean"), ("Fx_significant_upcrossing", "significant (up-crossing)"),
         ("Fx_max", "maximum")]
COST = ("wall_time", "particle_steps_per_second")  # averaged over the runs that recorded them


def num(s):
    try:
        return float(s)
    except ValueError:
        return float("nan")


def group(runs, key):
    """runs.csv rows by the value of the varied key, in order of first appearance."""
    groups = {}
    for r in runs:
        groups.setdefault(r[key], []).append(r)
    return groups


def aggregate(runs, key):
    """study.csv rows from runs.csv (a study stopped before it wrote study.csv, runs appended from
    several studies): one per value of the varied key, in order of first appearance; mean and 95 %
    half-width t(0.975, n-1)·s/√n per setting, as brash study computes them."""
    rows = []
    for rs in group(runs, key).values():
        row = {key: rs[0][key], "seeds": str(len(rs)), "failed": "0"}
        for col in rs[0]:
            if col in ("setting", "seed", key) or col.endswith("_ci95"):
                continue
            try:
                x = [float(r[col]) for r in rs]
            except ValueError:
                continue
            if col in COST:  # a run whose cost was not recorded (nan) leaves the mean to the others
                recorded = [v for v in x if not math.isnan(v)]
                row[col + "_n"] = str(len(recorded))
                x = recorded or [float("nan")]
            m, ci = mean_ci(x)
            row[col], row[col + "_ci95"] = str(m), str(ci)
        rows.append(row)
    return rows


def pool(row, runs, key):
    """A study.csv row (n seeds: a mean and a 95 % half-width per column) pooled with the per-run
    rows of other seeds: the row's seeds enter with Σx = n·m and Σx² = (n−1)·s² + n·m², where
    s = h·√n / t(0.975, n−1), so the result equals aggregating all the runs, up to the precision the
    row carries. A column without the row's half-width (nan: the cost and particle columns of the
    transcribed rows) is averaged over the runs that recorded it, the row counting n times."""
    n0 = int(row["seeds"])
    out = {key: row[key], "seeds": str(n0 + len(runs)), "failed": row.get("failed", "0")}
    for col in row:
        if col in (key, "seeds", "failed", "setting", "seed") or col.endswith("_ci95") or col.endswith("_n"):
            continue
        try:
            x = [float(r[col]) for r in runs]
        except (KeyError, ValueError):
            continue
        m0, h0 = num(row[col]), num(row.get(col + "_ci95", "nan"))
        if col in COST or math.isnan(h0):
            w0 = 0 if math.isnan(m0) else int(row.get(col + "_n", n0))
            rec = [v for v in x if not math.isnan(v)]
            w = w0 + len(rec)
            m = ((w0 * m0 if w0 else 0.0) + sum(rec)) / w if w else float("nan")
            out[col], out[col + "_ci95"] = str(m), "nan"
            if col in COST:
                out[col + "_n"] = str(w)
            continue
        s0 = h0 * math.sqrt(n0) / t975(n0) if n0 > 1 else 0.0
        n = n0 + len(x)
        total = n0 * m0 + sum(x)
        squares = (n0 - 1) * s0 * s0 + n0 * m0 * m0 + sum(v * v for v in x)
        m = total / n
        sd = math.sqrt(max(0.0, (squares - n * m * m) / (n - 1)))
        out[col], out[col + "_ci95"] = str(m), str(t975(n) * sd / math.sqrt(n))
    return out


def merge(rows, runs, key):
    """study.csv's rows with runs.csv's: a setting that runs.csv has and study.csv lacks comes from
    runs.csv (a study stopped before it wrote study.csv, runs merged in); one whose runs all have
    seeds above the study.csv row's count (its seeds are 1 … n: brash study's default run.seed is 1)
    is pooled with that row (seeds added later); one that shares seeds with it comes from runs.csv
    where it has more seeds. Returns the rows and what was taken, for the log."""
    rows, taken = list(rows), []
    at = {o[key]: i for i, o in enumerate(rows)}
    for value, mine in group(runs, key).items():
        i = at.get(value)
        if i is None:
            rows.append(aggregate(mine, key)[0])
            taken.append("%s from runs.csv" % value)
        elif min(int(x["seed"]) for x in mine) > int(rows[i]["seeds"]):
            taken.append("%s: study.csv's %s seeds pooled with %d from runs.csv" % (value, rows[i]["seeds"], len(mine)))
            rows[i] = pool(rows[i], mine, key)
        elif len(mine) > int(rows[i]["seeds"]):
            rows[i] = aggregate(mine, key)[0]
            taken.append("%s from runs.csv (more seeds)" % value)
    return rows, taken


REFERENCE_SEEDS = (3, 2)  # the seeds a reference needs, the most first (finest_row)


def finest_row(rows, key, rule, seeded=True):
    """The finest setting of `rows` by `rule`; with `seeded`, the finest among those with three or
    more seeds, else two or more (a difference needs the reference's interval, and two seeds' is
    3.6× wider than three's at the same scatter, 12.706/√2 against 4.303/√3). A finer setting with
    fewer seeds is compared with it, marked as having no interval where it has one seed."""
    if seeded:
        for least in REFERENCE_SEEDS:
            pool = [r for r in rows if num(r.get("seeds", "1")) >= least]
            if pool:
                rows = pool
                break
    if rule in ("max", "min"):
        vals = [num(r[key]) for r in rows]
        pick = max(vals) if rule == "max" else min(vals)
        return rows[vals.index(pick)]
    for wanted in (rule if isinstance(rule, tuple) else (rule,)):  # the first present is the finest
        for r in rows:
            if r[key] == wanted:
                return r
    return rows[0]


def table(name, rows, key, rule, label):
    ref = finest_row(rows, key, rule) if rule else None
    ref_note = " (finest)" if ref is not None and ref is finest_row(rows, key, rule, seeded=False) else " (reference)"
    out = ["### %s (%s)" % (label, name), ""]
    head = "| %s | seeds | " % key + " | ".join("F_x %s (N)" % s for _, s in STATS)
    head += " | DEM steps | particles (end) | wall (s) | particle-steps/s |"
    out += [head, "|" + "---|" * (6 + len(STATS))]
    for r in rows:
        cells = []
        for col, _ in STATS:
            m, ci = num(r[col]), num(r[col + "_ci95"])
            text = "%.4g ± %.2g" % (m, ci) if not math.isnan(ci) else "%.4g" % m
            if ref is not None and r is not ref:
                d = m - num(ref[col])
                comb = math.hypot(ci, num(ref[col + "_ci95"]))
                if math.isnan(comb):
                    text += " (%+.0f %%, one seed: no interval)" % (100.0 * d / num(ref[col])) if num(ref[col]) else ""
                elif abs(d) > comb:
                    text += " (**%+.0f %%**)" % (100.0 * d / num(ref[col])) if num(ref[col]) else ""
                else:
                    text += " (≈)"
            elif r is ref:
                text += ref_note
            cells.append(text)
        cost = []
        for col in COST:
            text = "%.3g" % num(r[col])
            n = r.get(col + "_n")
            if n is not None and n != r["seeds"] and not math.isnan(num(r[col])):
                text += " (%s of %s seeds)" % (n, r["seeds"])
            cost.append(text)
        out.append("| %s | %s | %s | %.3g | %.0f | %s |" % (
            r[key], r["seeds"], " | ".join(cells), num(r["steps"]), num(r["particles"]), " | ".join(cost)))
    return "\n".join(out) + "\n"


def splice(doc, tables):
    """Replaces, inside doc's <!-- tables --> ... <!-- /tables -->, the table lines under each heading
    of `tables` (heading -> table lines) and returns the new text and the headings not found."""
    lines = doc.split("\n")
    begin, end = lines.index("<!-- tables -->"), lines.index("<!-- /tables -->")
    missing = []
    for heading, rows in tables.items():
        try:
            h = lines.index(heading, begin, end)
        except ValueError:
            missing.append(heading)
            continue
        i = h + 1
        while i < end and not lines[i].startswith("|"):
            i += 1
        j = i
        while j < end and lines[j].startswith("|"):
            j += 1
        lines[i:j] = rows
        end += len(rows) - (j - i)
    return "\n".join(lines), missing


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("study_dir")
    ap.add_argument("--figures", default=None)
    ap.add_argument("--update", default=None, help="markdown page whose tables to replace")
    a = ap.parse_args()
    tables = {}
    figs = a.figures or os.path.join(a.study_dir, "figures")
    os.makedirs(figs, exist_ok=True)
    for name, (key, rule, label) in SWEEPS.items():
        path = os.path.join(a.study_dir, name, "study.csv")
        runs_path = os.path.join(a.study_dir, name, "runs.csv")
        rows = read(path) if os.path.exists(path) else []
        if os.path.exists(runs_path):
            rows, taken = merge(rows, read(runs_path), key)
            if taken:
                print("(%s: %s)\n" % (name, "; ".join(taken)))
        if not rows:
            continue
        text = table(name, rows, key, rule, label)
        print(text)
        lines = text.rstrip("\n").split("\n")
        tables[lines[0]] = [ln for ln in lines if ln.startswith("|")]
        fig, ax = plt.subplots(figsize=(6, 4))
        ref = finest_row(rows, key, rule) if rule else rows[0]
        for col, stat in STATS:
            # Each statistic relative to the reference setting's (the table's): the three share one axis.
            scale = num(ref[col]) if num(ref[col]) else 1.0
            x = [num(r["wall_time"]) for r in rows]
            y = [num(r[col]) / scale for r in rows]
            e = [0.0 if math.isnan(num(r[col + "_ci95"])) else num(r[col + "_ci95"]) / scale for r in rows]
            ax.errorbar(x, y, yerr=e, marker="o", capsize=3, label=stat)
            for xi, yi, r in zip(x, y, rows):
                ax.annotate(r[key], (xi, yi), fontsize=7, xytext=(3, 3), textcoords="offset points")
        # A two-seed interval (t(0.975, 1) = 12.7) can span several times the values: the axis is
        # kept to 0–2.5 of the reference setting's value and a note says the bars are cut.
        lo, hi = ax.get_ylim()
        if lo < 0.0 or hi > 2.5:
            ax.set_ylim(max(lo, 0.0), min(hi, 2.5))
            ax.text(0.99, 0.02, "error bars cut at the axis", transform=ax.transAxes, ha="right", fontsize=7)
        ax.set_xscale("log")
        ax.set_xlabel("wall time per run (s)")
        ax.set_ylabel("F_x statistic / the reference setting's" if rule else "F_x statistic / the first row's")
        ax.axhline(1.0, color="0.7", lw=0.8)
        ax.set_title("%s: load against cost" % label, fontsize=9)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(figs, "accuracy_%s.png" % name), dpi=120)
        plt.close(fig)
    print("figures in", figs)
    if a.update:
        with open(a.update) as f:
            new, missing = splice(f.read(), tables)
        with open(a.update, "w") as f:
            f.write(new)
        print("updated the tables of", a.update, "".join("; not found there: " + m for m in missing))


if __name__ == "__main__":
    main()
