#!/usr/bin/python3
"""Tables and figures of study 1 (scripts/study_broken_ice.sh, docs/studies/broken_ice_model_test.md).

    /usr/bin/python3 scripts/study_broken_ice.py STUDY_DIR [--figures docs/studies/figures]

Reads STUDY_DIR/<part>/v<velocity>/runs.csv and the runs' history.h5, whose statistics it takes from
`brash stats --json` (docs/design/PHYSICS.md §4: mean = mean of the load peaks, significant = mean of
their highest third, maximum, time mean, peaks per minute). Prints markdown tables: per part and
velocity each statistic's mean over the seeds ± the 95 % Student-t half-width and its ratio to the
measured model-test load (docs/design/VERIFICATION.md); each part's change of the significant load
against the reference (Welch 95 %); the load–velocity exponents (least squares of ln F on ln v over a
part's runs); the issue-28 targets. Writes PNG figures: histories, statistics against velocity with the
measured points, and a top view of the field at the end of a run (its last VTK frame).
"""
import argparse
import glob
import math
import os

import h5py
import matplotlib
import numpy as np

from study_common import brash_stats, mean_ci, read_csv, save_log_x, t975

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# docs/design/VERIFICATION.md: measured mean / significant / maximum ice load of the model test, N.
MEASURED = {0.05: (160.0, 360.0, 640.0), 0.125: (1290.0, 2170.0, 3950.0)}
STATS = ("mean", "significant", "maximum")
PARTS = ("reference", "soft", "pushed", "powerlaw", "field2x", "layers3", "final")
LABEL = {"reference": "reference", "soft": "E = 10⁸ Pa", "pushed": "pushed edge", "powerlaw": "power-law floes",
         "field2x": "field ×2", "layers3": "3 layers", "final": "final"}
TARGET = {"mean": 0.25, "significant": 0.25, "maximum": 0.40}  # issue 28: within 25 % / 40 % of measured


def fmt(m, ci):
    return f"{m:.4g}" if math.isnan(ci) else f"{m:.4g} ± {ci:.2g}"


# runs.csv columns of the F_x statistics (brash study writes the statistics of `brash stats`).
ROW_STATS = {"mean": "Fx_mean", "significant": "Fx_significant", "maximum": "Fx_max",
             "time_mean": "Fx_time_mean", "peaks": "Fx_peaks", "peaks_per_minute": "Fx_peaks_per_minute",
             "loaded_fraction": "Fx_loaded_fraction"}


def load(study):
    """{part: {v: [(runs.csv row, run dir, F_x statistics)]}} for the runs that finished. A run whose
    directory is on this machine is read again with `brash stats`; one made elsewhere (its row
    committed to docs/data and copied in by study_broken_ice.sh) is read from its runs.csv row."""
    out = {}
    for part in PARTS:
        for path in sorted(glob.glob(os.path.join(study, part, "v*", "runs.csv"))):
            v = float(os.path.basename(os.path.dirname(path))[1:])
            for row in read_csv(path):
                d = os.path.join(os.path.dirname(path), "runs", f"{int(row['setting']):03d}_seed{row['seed']}")
                if os.path.exists(os.path.join(d, "history.h5")):
                    st = brash_stats(d)["x"]
                else:
                    st = {k: float(row[c]) for k, c in ROW_STATS.items()}
                out.setdefault(part, {}).setdefault(v, []).append((row, d, st))
    # A final setting run at 0.075 m/s alone is the reference (study_broken_ice.sh with FINAL_SETS
    # empty): the reference's runs at the other speeds are its own.
    if "final" in out and "reference" in out and set(out["final"]) == {0.075}:
        for v, runs in out["reference"].items():
            out["final"].setdefault(v, runs)
    return out


def exponent(runs_by_v, stat):
    vs = np.array([v for v, runs in runs_by_v.items() for _ in runs])
    fs = np.array([st[stat] for runs in runs_by_v.values() for _, _, st in runs])
    ok = fs > 0
    if len(set(vs[ok])) < 2:
        return float("nan")
    return np.polyfit(np.log(vs[ok]), np.log(fs[ok]), 1)[0]


def welch(a, b):
    """Difference of means b − a and its Welch 95 % half-width (nan with fewer than 2 each)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    if len(a) < 2 or len(b) < 2:
        return b.mean() - a.mean(), float("nan")
    va, vb = a.var(ddof=1) / len(a), b.var(ddof=1) / len(b)
    dof = (va + vb) ** 2 / (va ** 2 / (len(a) - 1) + vb ** 2 / (len(b) - 1))
    return b.mean() - a.mean(), t975(max(2, int(round(dof)) + 1)) * math.sqrt(va + vb)


def table_parts(data):
    print("### F_x per part and velocity (N; ratio to the measured in brackets)\n")
    print("| part | v (m/s) | runs | peaks per minute | mean | significant | maximum | time mean | wall per run (s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for part, by_v in data.items():
        for v in sorted(by_v):
            runs = by_v[v]
            cells = []
            for k, c in enumerate(STATS):
                m, ci = mean_ci([st[c] for _, _, st in runs])
                ratio = f" ({m / MEASURED[v][k]:.2f})" if v in MEASURED else ""
                cells.append(fmt(m, ci) + ratio)
            cells.append(fmt(*mean_ci([st["time_mean"] for _, _, st in runs])))
            per_min = fmt(*mean_ci([st["peaks_per_minute"] for _, _, st in runs]))
            wall = np.mean([float(r["wall_time"]) for r, _, _ in runs])
            print(f"| {LABEL[part]} | {v} | {len(runs)} | {per_min} | " + " | ".join(cells) + f" | {wall:.0f} |")
    print("\nMeasured (docs/design/VERIFICATION.md): 160 / 360 / 640 N at 0.05 m/s, 1,290 / 2,170 / 3,950 N at "
          "0.125 m/s; 0.075 m/s withheld.")


def table_changes(data):
    if "reference" not in data:
        return
    print("\n### Significant load against the reference (N, Welch 95 %)\n")
    print("| part | v (m/s) | change | ratio to the reference | beyond the interval |")
    print("|---|---|---|---|---|")
    ref = data["reference"]
    for part, by_v in data.items():
        if part == "reference":
            continue
        for v in sorted(by_v):
            if v not in ref:
                continue
            a = [st["significant"] for _, _, st in ref[v]]
            b = [st["significant"] for _, _, st in by_v[v]]
            d, ci = welch(a, b)
            beyond = "—" if math.isnan(ci) else ("yes" if abs(d) > ci else "no")
            print(f"| {LABEL[part]} | {v} | {fmt(d, ci)} | {np.mean(b) / np.mean(a):.2f} | {beyond} |")


def table_exponents(data):
    print("\n### Load–velocity exponent n (F ∝ vⁿ, least squares over a part's runs; target 1.6–2.4)\n")
    print("| part | mean | significant | maximum | peaks per minute |")
    print("|---|---|---|---|---|")
    meas = [math.log(MEASURED[0.125][k] / MEASURED[0.05][k]) / math.log(2.5) for k in range(3)]
    for part, by_v in data.items():
        cells = [f"{exponent(by_v, c):.2f}" for c in STATS + ("peaks_per_minute",)]
        print(f"| {LABEL[part]} | " + " | ".join(cells) + " |")
    print("| measured | " + " | ".join(f"{n:.2f}" for n in meas) + " | — |")


def table_targets(data, part):
    by_v = data.get(part)
    if not by_v:
        return
    print(f"\n### Issue-28 targets, part '{LABEL[part]}'\n")
    print("| target | value | met |")
    print("|---|---|---|")
    for v in sorted(set(by_v) & set(MEASURED)):
        for k, c in enumerate(STATS):
            r = np.mean([st[c] for _, _, st in by_v[v]]) / MEASURED[v][k]
            print(f"| {c} at {v} m/s within {TARGET[c]:.0%} | {r:.2f} × measured | {'yes' if abs(r - 1) <= TARGET[c] else 'no'} |")
    for c in STATS:
        n = exponent(by_v, c)
        print(f"| exponent of {c} in 1.6–2.4 | {n:.2f} | {'yes' if 1.6 <= n <= 2.4 else 'no'} |")
    ppm = [np.mean([st["peaks_per_minute"] for _, _, st in by_v[v]]) for v in sorted(by_v)]
    grows = all(b > a for a, b in zip(ppm, ppm[1:]))
    print(f"| peaks per minute grow with speed | {' → '.join(f'{p:.0f}' for p in ppm)} | {'yes' if grows else 'no'} |")


def local_run(runs, name):
    """The directory of the first run (in seed order) whose `name` is on this machine, or None."""
    return next((d for _, d, _ in runs if glob.glob(os.path.join(d, name))), None)


def figure_histories(data, path):
    parts = [p for p in ("reference", "final") if p in data]
    vs = sorted({v for p in parts for v in data[p] if local_run(data[p][v], "history.h5")})
    if not vs:
        print(f"(no run history on this machine: {path} kept)")
        return
    fig, axes = plt.subplots(len(vs), 1, figsize=(9, 2.6 * len(vs)), sharex=True, squeeze=False)
    for ax, v in zip(axes[:, 0], vs):
        for p in parts:
            run = local_run(data[p].get(v, []), "history.h5")
            if run is None:
                continue
            with h5py.File(os.path.join(run, "history.h5"), "r") as h:
                ax.plot(h["/time"][:], h["/ice_load/force"][:, 0] / 1e3, lw=0.5, label=LABEL[p], alpha=0.85)
        for val, ls in zip(MEASURED.get(v, ()), (":", "--", "-.")):
            ax.axhline(val / 1e3, color="k", ls=ls, lw=0.8)
        ax.set_ylabel("F_x (kN)")
        ax.set_title(f"v = {v} m/s, first seed here (black: measured mean, significant, maximum)", fontsize=9)
        ax.legend(loc="upper right", fontsize=8)
    axes[-1, 0].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def figure_load_velocity(data, path):
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2))
    for k, (ax, c) in enumerate(zip(axes, STATS)):
        for j, (part, by_v) in enumerate(data.items()):
            vs = sorted(by_v)
            ms = [mean_ci([st[c] for _, _, st in by_v[v]]) for v in vs]
            ax.errorbar(vs, [m for m, _ in ms], yerr=[0 if math.isnan(ci) else ci for _, ci in ms], marker="o",
                        ms=4, lw=1, capsize=3, color=f"C{j}", label=LABEL[part])
        mv = sorted(MEASURED)
        ax.plot(mv, [MEASURED[v][k] for v in mv], "k*", ms=12, label="measured")
        ax.set_yscale("log")
        ax.set_title(f"F_x {c} (mean over seeds ± 95 %)", fontsize=9)
        save_log_x(fig, ax, "current speed v (m/s)", "F_x (N)", path, 7)


def figure_field(data, path):
    """Top view at the end of the first run of the reference (and the pushed part) at the highest speed."""
    import vtk  # noqa: E402 (Debian's python3-vtk9)
    from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402
    parts = [p for p in ("reference", "field2x", "pushed", "final")
             if p in data and local_run(data[p][max(data[p])], "vtk/particles_*.vtu")]
    if not parts:
        print(f"(no VTK frames on this machine: {path} kept)")
        return
    fig, axes = plt.subplots(len(parts), 1, figsize=(10, 3.6 * len(parts)), squeeze=False)
    for ax, p in zip(axes[:, 0], parts):
        v = max(data[p])
        run = local_run(data[p][v], "vtk/particles_*.vtu")
        frames = sorted(glob.glob(os.path.join(run, "vtk", "particles_*.vtu")))
        reader = vtk.vtkXMLUnstructuredGridReader()
        reader.SetFileName(frames[-1])
        reader.Update()
        grid = reader.GetOutput()
        x = vtk_to_numpy(grid.GetPoints().GetData())
        vel = grid.GetPointData().GetArray("velocity")
        speed = np.linalg.norm(vtk_to_numpy(vel), axis=1) if vel is not None else np.zeros(len(x))
        sc = ax.scatter(x[:, 0], x[:, 1], c=speed, s=0.3, cmap="viridis", vmin=0, vmax=2 * v)
        ax.add_patch(plt.Circle((0, 0), 0.275, color="r"))
        ax.set_aspect("equal")
        ax.set_xlim(x[:, 0].min() - 0.5, min(x[:, 0].max(), 8.0) + 0.5)
        ax.set_ylim(x[:, 1].min() - 0.2, x[:, 1].max() + 0.2)
        ax.set_title(f"{LABEL[p]}, v = {v} m/s, seed {os.path.basename(run).split('seed')[-1]}, t = end of run "
                     "(colour: speed, m/s)", fontsize=9)
        fig.colorbar(sc, ax=ax, shrink=0.8)
    axes[-1, 0].set_xlabel("x (m)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("study")
    ap.add_argument("--figures", default="docs/studies/figures")
    a = ap.parse_args()
    os.makedirs(a.figures, exist_ok=True)
    data = load(a.study)
    if not data:
        raise SystemExit(f"{a.study}: no finished runs under <part>/v<velocity>/")
    table_parts(data)
    table_changes(data)
    table_exponents(data)
    table_targets(data, "final" if "final" in data else "reference")
    figure_histories(data, os.path.join(a.figures, "broken_ice_histories.png"))
    figure_load_velocity(data, os.path.join(a.figures, "broken_ice_load_velocity.png"))
    figure_field(data, os.path.join(a.figures, "broken_ice_field.png"))


if __name__ == "__main__":
    main()
