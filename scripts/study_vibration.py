#!/usr/bin/python3
"""Tables and figures of study 3 (scripts/study_vibration.sh, docs/studies/ice_induced_vibration.md).

    /usr/bin/python3 scripts/study_vibration.py STUDY_DIR [--figures docs/studies/figures]

For each run STUDY_DIR/{modal,shell}_v<v>/ (after output.spin_up): the ice load F_x and the top
displacement u_x; the response amplitude (standard deviation of u_x, and half its peak-to-peak);
the dominant frequencies of load and response (largest peak of the one-sided power spectral density
of the detrended signal, Welch's method with 4 s Hann segments, half overlap; for the load, its
fundamental: the largest peak in 0.2 Hz – 1.5·f₁, since a spiky load has strong harmonics); the
ratio of the load's fundamental to the first natural frequency f₁; and the regime:
  lock-in:        the load's fundamental at f₁ (within 10 %) and the response's velocity amplitude
                  2π·f₁·σ_u·√2 at least half the ice speed (the structure moves with the ice for
                  part of each cycle, which is what lowers the relative strain rate);
  load at f₁:     the load's fundamental at f₁ but the response's velocity amplitude below that;
  intermittent:   the load's fundamental below 0.5·f₁ (saw-tooth: build-up, then a drop);
  continuous:     otherwise (a broad-band load, a small response at f₁).
"""
import argparse
import glob
import json
import os

import h5py
import matplotlib
import numpy as np

from study_common import save_log_x

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def psd(x, dt, seg=4.0):
    """One-sided PSD by Welch's method (Hann window, 50 % overlap), detrended segments."""
    n = min(len(x), max(16, int(round(seg / dt))))
    step = n // 2
    w = np.hanning(n)
    acc, count = None, 0
    for s in range(0, len(x) - n + 1, step):
        y = x[s:s + n]
        y = y - np.polyval(np.polyfit(np.arange(n), y, 1), np.arange(n))
        p = np.abs(np.fft.rfft(y * w)) ** 2 * 2 * dt / (w ** 2).sum()
        acc = p if acc is None else acc + p
        count += 1
    return np.fft.rfftfreq(n, dt), acc / max(count, 1)


def dominant(f, p, fmin=0.2):
    m = f >= fmin
    return f[m][np.argmax(p[m])]


def load(run):
    with open(os.path.join(run, "summary.json")) as fh:
        s = json.load(fh)
    with h5py.File(os.path.join(run, "history.h5"), "r") as h:
        names = [n.decode() if isinstance(n, bytes) else n for n in h["/structure/monitor_names"][:]]
        t = h["/time"][:]
        d = dict(t=t, F=h["/ice_load/force"][:, 0], u=h["/structure/displacement"][:, names.index("top"), 0],
                 f1=float(h["/structure/modes/frequency"][0]) if "/structure/modes/frequency" in h else None,
                 broken=h["/bonds/broken"][:], scene=h.attrs["scene"])
    d["summary"] = s
    d["from"] = s["ice_load_statistics"]["from"]
    return d


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("study")
    ap.add_argument("--figures", default="docs/studies/figures")
    a = ap.parse_args()
    os.makedirs(a.figures, exist_ok=True)
    runs = {}
    for r in glob.glob(os.path.join(a.study, "*_v*")):
        if os.path.isdir(r) and os.path.exists(os.path.join(r, "summary.json")):
            model, v = os.path.basename(r).split("_v")
            runs[(model, float(v))] = load(r)
    f1 = next((d["f1"] for d in runs.values() if d["f1"]), None)
    print(f"first natural frequency f1 = {f1:.3f} Hz (modal analysis of the scene)\n")
    print("| model | v (m/s) | F_x time mean (kN) | F_x max (kN) | σ_u top (mm) | u top p-p/2 (mm) | load fundamental (Hz) | ÷ f₁ "
          "| f_resp (Hz) | 2π f₁ σ_u √2 / v | regime | broken bonds | wall (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    rows = {}
    for (model, v) in sorted(runs, key=lambda k: (k[0] != "modal", k[1])):
        d = runs[(model, v)]
        m = d["t"] > d["from"]
        t, F, u = d["t"][m], d["F"][m], d["u"][m]
        dt = float(np.median(np.diff(t)))
        fF, pF = psd(F, dt)
        fu, pu = psd(u, dt)
        band = fF <= 1.5 * f1
        f_load, f_resp = dominant(fF[band], pF[band]), dominant(fu, pu)
        su = u.std()
        ratio_v = 2 * np.pi * f1 * su * np.sqrt(2) / v
        if abs(f_load / f1 - 1) <= 0.1:
            regime = "lock-in" if ratio_v >= 0.5 else "load at f₁"
        elif f_load < 0.5 * f1:
            regime = "intermittent"
        else:
            regime = "continuous"
        rows[(model, v)] = dict(fF=fF, pF=pF, fu=fu, pu=pu)
        print(f"| {model} | {v} | {F.mean() / 1e3:.1f} | {F.max() / 1e3:.1f} | {su * 1e3:.3f} | "
              f"{(u.max() - u.min()) / 2 * 1e3:.3f} | {f_load:.2f} | {f_load / f1:.2f} | {f_resp:.2f} | {ratio_v:.2f} | "
              f"{regime} | {int(d['broken'][-1])} | {d['summary']['wall_time']:.0f} |")

    modal = sorted(v for (mdl, v) in runs if mdl == "modal")
    fig, axes = plt.subplots(len(modal), 1, figsize=(9, 2.4 * len(modal)), sharex=True)
    axes = np.atleast_1d(axes)
    for ax, v in zip(axes, modal):
        d = runs[("modal", v)]
        ax.plot(d["t"], d["F"] / 1e3, lw=0.5, color="C0")
        ax.set_ylabel("F_x (kN)", color="C0")
        ax2 = ax.twinx()
        ax2.plot(d["t"], d["u"] * 1e3, lw=0.8, color="C3")
        if ("shell", v) in runs:
            ax2.plot(runs[("shell", v)]["t"], runs[("shell", v)]["u"] * 1e3, lw=0.8, color="C2", label="shell")
            ax2.legend(loc="upper left", fontsize=7)
        ax2.set_ylabel("u_x top (mm)", color="C3")
        ax.set_title(f"v = {v} m/s", fontsize=9)
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.figures, "vibration_histories.png"), dpi=120)

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4))
    for (model, v), r in sorted(rows.items()):
        ls = "-" if model == "modal" else "--"
        a1.semilogy(r["fF"], r["pF"], ls, lw=0.8, label=f"{model} {v} m/s")
        a2.semilogy(r["fu"], r["pu"], ls, lw=0.8, label=f"{model} {v} m/s")
    for ax, key in ((a1, "pF"), (a2, "pu")):
        top = max(r[key].max() for r in rows.values())
        ax.set_ylim(top * 1e-6, top * 3)
    for ax, title in ((a1, "ice load F_x: PSD (N²/Hz)"), (a2, "top displacement u_x: PSD (m²/Hz)")):
        ax.axvline(f1, color="k", lw=0.6, ls=":")
        ax.set_xlim(0, 6)
        ax.set_xlabel("frequency (Hz)")
        ax.set_title(title, fontsize=9)
    a2.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(a.figures, "vibration_spectra.png"), dpi=120)

    fig, ax = plt.subplots(figsize=(6, 4))
    for model, mk in (("modal", "o-"), ("shell", "s")):
        vs = sorted(v for (mdl, v) in runs if mdl == model)
        if not vs:
            continue
        amp = [runs[(model, v)]["u"][runs[(model, v)]["t"] > runs[(model, v)]["from"]].std() * 1e3 for v in vs]
        ax.plot(vs, amp, mk, label=f"{model}: σ of u_x top")
    save_log_x(fig, ax, "ice speed (m/s)", "response amplitude (mm)", os.path.join(a.figures, "vibration_amplitude.png"))


if __name__ == "__main__":
    main()
