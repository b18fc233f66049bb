#!/usr/bin/python3
"""Turns a brash run into PNG figures (Debian's python3-h5py and python3-matplotlib).

    /usr/bin/python3 scripts/plot_run.py DIR/history.h5 [-o FIGDIR]

Writes ice_load.png (interval-average load per direction with the mean, significant and maximum of
summary.json or of `brash stats`), structure.png (monitor displacements), spectrum.png (amplitude
spectra of the ice load and the first monitor's displacement), energy.png and waterline.png (polar:
mean contact pressure per sector at the waterline after spin-up, accumulated ice excursion and,
with an abrasion law, abrasion depth).
"""
import argparse
import json
import os

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def spectrum(t, x):
    dt = np.mean(np.diff(t))
    x = x - np.mean(x)
    amp = np.abs(np.fft.rfft(x * np.hanning(len(x)))) * 2.0 / len(x)
    return np.fft.rfftfreq(len(x), dt), amp


def save(fig, ax, xlabel, ylabel, path, **legend):
    """Labels the axes, adds the legend, writes the PNG and closes the figure."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    (fig if legend.pop("figure_legend", False) else ax).legend(fontsize=8, **legend)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("history")
    ap.add_argument("-o", "--output", default=None)
    a = ap.parse_args()
    out = a.output or os.path.join(os.path.dirname(os.path.abspath(a.history)), "figures")
    os.makedirs(out, exist_ok=True)
    summary_path = os.path.join(os.path.dirname(os.path.abspath(a.history)), "summary.json")
    stats = json.load(open(summary_path)).get("ice_load_statistics") if os.path.exists(summary_path) else None
    with h5py.File(a.history, "r") as f:
        t = f["/time"][:]
        if "/ice_load/force" in f:
            F = f["/ice_load/force"][:]
            fig, ax = plt.subplots(figsize=(9, 4.5))
            for d, name in enumerate("xyz"):
                ax.plot(t, F[:, d] / 1e3, lw=0.8, label="F" + name)
            if stats:
                s = stats["x"]
                for key, style in (("mean", "--"), ("significant", "-."), ("maximum", ":")):
                    ax.axhline(s[key] / 1e3, color="k", ls=style, lw=1, label="x " + key)
                ax.axvline(stats["from"], color="grey", lw=0.8)
            save(fig, ax, "time (s)", "ice load (kN)", os.path.join(out, "ice_load.png"), ncol=3)
        if "/structure/displacement" in f:
            U = f["/structure/displacement"][:]
            names = [n.decode() for n in f["/structure/monitor_names"][:]]
            fig, ax = plt.subplots(figsize=(9, 4.5))
            for k, name in enumerate(names):
                ax.plot(t, U[:, k, 0] * 1e3, lw=0.8, label=name + " x")
                ax.plot(t, U[:, k, 1] * 1e3, lw=0.8, label=name + " y")
            save(fig, ax, "time (s)", "displacement (mm)", os.path.join(out, "structure.png"))
            if "/ice_load/force" in f and len(t) > 16:
                fig, ax = plt.subplots(figsize=(9, 4.5))
                fr, a1 = spectrum(t, F[:, 0])
                ax.semilogy(fr, a1 + 1e-30, lw=0.8, label="ice load Fx (N)")
                fr, a2 = spectrum(t, U[:, 0, 0])
                ax2 = ax.twinx()
                ax2.semilogy(fr, a2 + 1e-30, lw=0.8, color="C1", label=names[0] + " x (m)")
                ax2.set_ylabel("displacement amplitude (m)")
                save(fig, ax, "frequency (Hz)", "load amplitude (N)", os.path.join(out, "spectrum.png"),
                     figure_legend=True)
        if "/waterline/pressure" in f and len(t) > 0:
            ang = np.radians(f["/waterline/sector_angle"][:])
            P = f["/waterline/pressure"][:]
            start = stats["from"] if stats else 0.0
            dt = np.diff(np.concatenate(([0.0], t)))
            w = np.where(t > start, dt, 0.0)
            p_mean = (P * w[:, None]).sum(axis=0) / max(w.sum(), 1e-300)
            width = 2 * np.pi / len(ang)
            panels = [("mean pressure (kPa)", p_mean / 1e3), ("excursion (m)", f["/waterline/excursion"][-1, :])]
            if np.any(f["/waterline/abrasion"][-1, :] > 0):
                panels.append(("abrasion (µm)", f["/waterline/abrasion"][-1, :] * 1e6))
            fig = plt.figure(figsize=(4.2 * len(panels), 4.5))
            for k, (label, values) in enumerate(panels):
                ax = fig.add_subplot(1, len(panels), k + 1, projection="polar")
                ax.bar(ang, values, width=width, bottom=0.0, color="C%d" % k, edgecolor="k", lw=0.3)
                ax.set_title(label, fontsize=9)
            fig.suptitle("waterline, after t = %.3g s (0° = +x, the ice drifts in +x)" % start, fontsize=9)
            fig.tight_layout()
            fig.savefig(os.path.join(out, "waterline.png"), dpi=120)
            plt.close(fig)
        fig, ax = plt.subplots(figsize=(9, 4.5))
        for name in ("kinetic", "rotational", "elastic", "dissipated", "water_work", "external_work", "structure", "residual"):
            if "/energy/" + name in f:
                ax.plot(t, f["/energy/" + name][:], lw=0.8, label=name)
        save(fig, ax, "time (s)", "energy (J)", os.path.join(out, "energy.png"))
    print("figures in", out)


if __name__ == "__main__":
    main()
