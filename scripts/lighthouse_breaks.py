#!/usr/bin/python3
"""Maps where and when a lighthouse run's bonds broke (docs/studies/level_ice_lighthouse.md
"Fracture energy and the lattice's direction"): one panel per run, each break at its plan position
coloured by its time, to T_END; the cylinder grey; the drift upward.

Usage: scripts/lighthouse_breaks.py OUT.png T_END LABEL=RUN_DIR [LABEL=RUN_DIR ...]
The plan reaches upstream to the farthest break (at least 30 m).
Reads RUN_DIR/history.h5 (/bonds/events: t, x, y, z, kind), also while the run writes it (SWMR).
"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    out, t_end = sys.argv[1], float(sys.argv[2])
    runs = [a.split("=", 1) for a in sys.argv[3:]]
    fig, axs = plt.subplots(1, len(runs), figsize=(3.0 * len(runs), 6.5), sharey=True, squeeze=False)
    sc = None
    x_min = -30.0
    for ax, (label, d) in zip(axs[0], runs):
        with h5py.File(d + "/history.h5", "r", swmr=True) as f:
            ev = f["bonds/events"][:]
            radius = 0.5 * float(f.attrs["structure_diameter"]) if "structure_diameter" in f.attrs else 3.6
        ev = ev[ev[:, 0] <= t_end]
        if len(ev):
            x_min = min(x_min, float(ev[:, 1].min()) - 1.0)
        far = np.mean(np.hypot(ev[:, 1], ev[:, 2]) - radius > 0.25) * 100 if len(ev) else 0
        sc = ax.scatter(ev[:, 2], ev[:, 1], c=ev[:, 0], s=0.2, cmap="viridis", vmin=0, vmax=t_end, rasterized=True)
        ax.add_patch(plt.Circle((0, 0), radius, color="0.55"))
        ax.set_xlim(-9, 9)
        ax.set_aspect("equal")
        ax.set_title(f"{label}\n{len(ev):,} breaks to {t_end:g} s\n{far:.0f} % beyond 0.25 m", fontsize=8)
        ax.set_xlabel("y (m)")
    for ax in axs[0]:
        ax.set_ylim(x_min, 4)
    axs[0][0].set_ylabel("x (m), drift upward")
    fig.colorbar(sc, ax=axs[0].tolist(), label="time of break (s)", shrink=0.7)
    fig.savefig(out, dpi=130, bbox_inches="tight")


if __name__ == "__main__":
    main()
