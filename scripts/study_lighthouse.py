#!/usr/bin/python3
"""Tables and figures of study 2 (scripts/study_lighthouse.sh, docs/studies/level_ice_lighthouse.md).

    /usr/bin/python3 scripts/study_lighthouse.py STUDY_DIR [--figures docs/studies/figures]

Per velocity run STUDY_DIR/v<v>/: the ice load statistics (`brash stats --json`, docs/design/PHYSICS.md §4:
mean of the load peaks, significant, maximum, time mean, loaded fraction) against ISO 19906's global
crushing load for the 7.2 m lighthouse and 0.5 m ice (docs/design/VERIFICATION.md: F = p_G·w·h, plausibility
band 0.3–1.5 × F), and the waterline datasets: the time-mean contact pressure per sector (after the
spin-up), its largest interval mean, the sliding excursion and the abrasion depth per sector at the
end. Prints markdown tables and writes PNG figures.
"""
import argparse
import glob
import json
import os

import h5py
import matplotlib
import numpy as np

from study_common import brash_stats

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def iso19906(w, h, c_r=1.8e6):
    """ISO 19906 (2010) global crushing, docs/design/VERIFICATION.md: p_G = C_R (h/h1)^n (w/h)^m, h1 = 1 m."""
    n = -0.5 + h / 5.0 if h < 1.0 else -0.3
    return c_r * h ** n * (w / h) ** -0.16 * w * h


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("study")
    ap.add_argument("--figures", default="docs/studies/figures")
    ap.add_argument("--waterline-from", type=float, default=0.5, help="start of the waterline window, s")
    a = ap.parse_args()
    os.makedirs(a.figures, exist_ok=True)
    W, H = 7.2, 0.5
    F_iso = iso19906(W, H)
    runs = [p for p in glob.glob(os.path.join(a.study, "v*")) if os.path.isdir(p)]
    runs = sorted(runs, key=lambda p: float(os.path.basename(p)[1:]))
    runs = [r for r in runs if os.path.exists(os.path.join(r, "summary.json"))]
    print(f"ISO 19906 global crushing load for w = {W} m, h = {H} m, C_R = 1.8 MPa: {F_iso / 1e6:.2f} MN; "
          f"plausibility band 0.3–1.5 × = {0.3 * F_iso / 1e6:.2f}–{1.5 * F_iso / 1e6:.2f} MN\n")
    print("Three windows: after the scene's spin-up (output.spin_up); from 0.5 s (the crushing that "
          "starts at once from the indented state included); and the first crushing phase, from 0.5 s "
          "until the load falls below 5 % of its largest value so far for 0.5 s.\n")
    print("| v (m/s) | window | load peaks | F_x mean of peaks (MN) | F_x significant (MN) | F_x maximum (MN) | F_x time mean (MN) | loaded | significant / ISO | in band | broken bonds | wall (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    data = {}
    for r in runs:
        v = float(os.path.basename(r)[1:])
        with open(os.path.join(r, "summary.json")) as f:
            s = json.load(f)
        t_spin = s["ice_load_statistics"]["from"]
        with h5py.File(os.path.join(r, "history.h5"), "r") as h:
            t, F = h["/time"][:], h["/ice_load/force"][:, 0]
        # The first crushing phase: from 0.5 s until the load first falls below 5 % of its largest
        # value so far and stays there for 0.5 s (the sheet has lost contact).
        run_max, low_since, t_end = 0.0, None, t[-1]
        for tk, fk in zip(t, F):
            run_max = max(run_max, fk)
            if tk > 0.5 and fk < 0.05 * run_max:
                low_since = tk if low_since is None else low_since
                if tk - low_since >= 0.5:
                    t_end = low_since
                    break
            else:
                low_since = None
        windows = [(t_spin, None, "after spin-up"), (0.5, None, "from 0.5 s"), (0.5, t_end, "first crushing")]
        for t_from, t_to, label in windows:
            x = brash_stats(r, t_from, t_to)["x"]
            ratio = x["significant"] / F_iso
            span = f"{t_from:g}–{(t_to if t_to else s['simulated_time']):.1f} s"
            band = "yes" if 0.3 <= ratio <= 1.5 else "no"
            print(f"| {v} | {label}, {span} | {x['peaks']} | {x['mean'] / 1e6:.3f} | {x['significant'] / 1e6:.3f} | "
                  f"{x['maximum'] / 1e6:.3f} | {x['time_mean'] / 1e6:.3f} | {100 * x['loaded_fraction']:.0f} % | "
                  f"{ratio:.2f} | {band} | {s['n_bonds_broken']} | {s['wall_time']:.0f} |")
        with h5py.File(os.path.join(r, "history.h5"), "r") as h:
            t = h["/time"][:]
            m = t > a.waterline_from
            d = dict(t=t, F=h["/ice_load/force"][:, 0], angle=h["/waterline/sector_angle"][:],
                     p=h["/waterline/pressure"][:], exc=h["/waterline/excursion"][:],
                     abr=h["/waterline/abrasion"][:], mask=m)
            # Excursion and abrasion accumulated after the spin-up only.
            k0 = np.argmax(m)
            d["exc_w"] = d["exc"][-1] - d["exc"][k0]
            d["abr_w"] = d["abr"][-1] - d["abr"][k0]
            d["span"] = t[-1] - t[k0]
            data[v] = d

    print(f"\n### Waterline, per sector (from t = {a.waterline_from} s): time-mean pressure p̄, largest interval-mean "
          "pressure p_max, ice excursion and abrasion depth (law rate = b·p, b = 1 (mm/km)/MPa)\n")
    for v, d in data.items():
        pm = d["p"][d["mask"]].mean(axis=0)
        px = d["p"][d["mask"]].max(axis=0)
        front = np.argmax(pm)
        loaded = pm > 0.05 * pm.max()
        print(f"v = {v} m/s over {d['span']:.1f} s: the loaded arc (p̄ > 5 % of its largest) spans "
              f"{loaded.sum() * 360 / len(pm):.0f}° ({', '.join(f'{x:.0f}' for x in d['angle'][loaded])}°); "
              f"largest p̄ {pm.max() / 1e6:.3f} MPa at {d['angle'][front]:.0f}°, largest p_max "
              f"{px.max() / 1e6:.2f} MPa; excursion up to {d['exc_w'].max():.3f} m, abrasion up to "
              f"{d['abr_w'].max() * 1e9:.3g} nm (largest at {d['angle'][np.argmax(d['abr_w'])]:.0f}°), i.e. "
              f"{d['abr_w'].max() / (v * d['span']) * 1e6:.3g} mm per km of ice drift past the structure\n")
        print("| sector centre (°) | " + " | ".join(f"{x:.0f}" for x in d["angle"][loaded]) + " |")
        print("|---|" + "---|" * loaded.sum())
        print("| p̄ (MPa) | " + " | ".join(f"{x / 1e6:.3f}" for x in pm[loaded]) + " |")
        print("| excursion (m) | " + " | ".join(f"{x:.3f}" for x in d["exc_w"][loaded]) + " |")
        print("| abrasion (nm) | " + " | ".join(f"{x * 1e9:.3g}" for x in d["abr_w"][loaded]) + " |\n")

    fig, ax = plt.subplots(figsize=(9, 3.2))
    for v, d in data.items():
        ax.plot(d["t"], d["F"] / 1e6, lw=0.6, label=f"v = {v} m/s")
    ax.axhspan(0.3 * F_iso / 1e6, 1.5 * F_iso / 1e6, color="0.85", label="0.3–1.5 × ISO 19906")
    ax.axhline(F_iso / 1e6, color="k", lw=0.8)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("F_x (MN)")
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    fig.savefig(os.path.join(a.figures, "lighthouse_load.png"), dpi=120)

    fig, axes = plt.subplots(1, 3, figsize=(13, 4), subplot_kw=dict(projection="polar"))
    for v, d in data.items():
        th = np.radians(np.append(d["angle"], d["angle"][0]))
        close = lambda y: np.append(y, y[0])
        axes[0].plot(th, close(d["p"][d["mask"]].mean(axis=0) / 1e6), label=f"{v} m/s")
        axes[1].plot(th, close(d["exc_w"]), label=f"{v} m/s")
        axes[2].plot(th, close(d["abr_w"] / (v * d["span"]) * 1e6), label=f"{v} m/s")
    for ax, title in zip(axes, ("mean contact pressure (MPa)", "ice excursion (m)",
                                "abrasion per km of ice drift (mm/km; b = 1 (mm/km)/MPa)")):
        ax.set_title(title, fontsize=9)
        ax.set_theta_zero_location("E")
    axes[0].legend(fontsize=7, loc="lower left", bbox_to_anchor=(-0.2, -0.15))
    fig.tight_layout()
    fig.savefig(os.path.join(a.figures, "lighthouse_waterline.png"), dpi=120)


if __name__ == "__main__":
    main()
