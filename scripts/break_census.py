#!/usr/bin/python3
"""Where a level-ice run's bonds broke (issue 30's target: fewer than 10 % of breaks more than one
sphere diameter from the structure's skin): per run, the breaks by mode and by distance from the
skin, and the share of the far ones that lie out of the sheet's plane (the bond's midpoint more than
a sphere radius above the sheet's top or below its bottom: the sheet bent or buckled there, or its
pieces rafted).

Usage: scripts/break_census.py [--from T] [--to T] LABEL=RUN_DIR [LABEL=RUN_DIR ...]
Reads RUN_DIR/history.h5 (/bonds/events and the root attributes: the structure's outer diameter,
the ice thickness and density, the scene's water level, density and layers), also while the run
writes it (SWMR). Distances are from the cylinder's axis (the z axis) less its radius.
"""
import argparse
import tomllib

import h5py
import numpy as np

BINS = [0.0, 1.0, 2.0, 4.0, 8.0, 16.0, np.inf]  # distance from the skin, in sphere diameters


def census(run, t_from, t_to):
    with h5py.File(run + "/history.h5", "r", swmr=True) as f:
        ev = f["bonds/events"][:]
        attrs = dict(f.attrs)
    scene = tomllib.loads(attrs["scene"].decode() if isinstance(attrs["scene"], bytes) else attrs["scene"])
    radius = 0.5 * float(attrs["structure_outer_diameter"])
    h = float(attrs["ice_thickness"])
    ice = scene["ice"][0]
    r_sphere = h / (2.0 * int(ice["layers"]))
    water = scene.get("water", {})
    level = float(water.get("level", 0.0))
    bottom = level - float(attrs["ice_density"]) / float(water.get("density", 1025.0)) * h if water else -0.5 * h
    ev = ev[(ev[:, 0] >= t_from) & (ev[:, 0] <= t_to)]
    d = (np.hypot(ev[:, 1], ev[:, 2]) - radius) / (2.0 * r_sphere)
    out_of_plane = (ev[:, 3] > bottom + h + r_sphere) | (ev[:, 3] < bottom - r_sphere)
    return ev, d, out_of_plane


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--from", dest="t_from", type=float, default=0.0)
    ap.add_argument("--to", dest="t_to", type=float, default=np.inf)
    ap.add_argument("runs", nargs="+", metavar="LABEL=RUN_DIR")
    a = ap.parse_args()
    head = ["run", "breaks", "tension / shear / compression", "> 1 diameter"]
    head += [f"{lo:g}–{hi:g} d" for lo, hi in zip(BINS[:-1], BINS[1:])]
    head += ["far ones out of plane"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for item in a.runs:
        label, run = item.split("=", 1)
        ev, d, oop = census(run, a.t_from, a.t_to)
        n = len(ev)
        if n == 0:
            print(f"| {label} | 0 |" + " — |" * (len(head) - 2))
            continue
        modes = " / ".join(f"{int(np.sum(ev[:, 4] == k))}" for k in (1, 2, 3))
        far = d > 1.0
        hist, _ = np.histogram(d, BINS)
        row = [label, f"{n:,}", modes, f"{100.0 * far.mean():.0f} %"] + [f"{100.0 * c / n:.0f} %" for c in hist]
        row += [f"{100.0 * oop[far].mean():.0f} %" if far.any() else "—"]
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
