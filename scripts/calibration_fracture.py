#!/usr/bin/python3
"""Runs the notched-beam calibration scene (apps/scenes/calibration_notched.toml) over beam depths
and fracture energies and prints the tables of docs/calibration.md "Fracture toughness": the
fracture toughness K_Q and the work of fracture of each beam beside the lattice's closed forms,
and the size-independent toughness K_inf from the size-effect fit 1/K_Q^2 = (1 + W0/W)/K_inf^2
(Bazant & Planas 1998, ch. 6; RILEM TC 89-FMT 1990).

    /usr/bin/python3 scripts/calibration_fracture.py [--brash build/apps/brash] [--out DIR] [--quick]

--quick runs the 0.4 m beam only.
"""
import argparse
import json
import math
import os
import subprocess
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
R = 0.025                          # the scene's sphere radius (0.4 m / 16)
E_B, NU_B, LAM = 1.27e9, 0.3, 1.0  # the scene's bond modulus, Poisson ratio, radius ratio


def lattice_closed_forms(g_f):
    """The lattice's modulus E, shear modulus G_xz, fracture energy and LEFM toughness (plane stress,
    orthotropic with nu = 0: G = K^2/E * sqrt((1 + E/(2 G_xz))/2), Sih, Paris & Irwin 1965)."""
    e = math.pi / 4 * LAM ** 2 * E_B                      # axial bonds on cells of 4R^2
    g_xz = math.pi / 8 * LAM ** 2 * E_B / (2 * (1 + NU_B))  # shear springs, no rotation in pure shear
    g_lat = math.pi / 4 * LAM ** 2 * g_f                  # each bond of the crack plane takes G_f * A_b
    k = math.sqrt(e * g_lat / math.sqrt((1 + e / (2 * g_xz)) / 2))
    return e, g_xz, g_lat, k


def run(brash, out, depth, g_f):
    layers = int(round(depth / (2 * R)))
    sets = [f"ice.0.thickness={depth}", f"ice.0.layers={layers}",
            f"ice.0.region.x=[0.0,{4.5 * depth:.4f}]", f"calibration.span={4 * depth:.4f}",
            f"calibration.notch_depth={depth / 2:.4f}", f"calibration.rate={0.005 * depth:.6f}",
            f"ice.0.bonds.fracture_energy={g_f}", "run.duration=4.0"]
    args = [brash, "run", os.path.join(ROOT, "apps", "scenes", "calibration_notched.toml"), "-o", out,
            "--threads", "1"]
    for s in sets:
        args += ["--set", s]
    t0 = time.time()
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    return s["calibration"], s["particles"] if "particles" in s else None, time.time() - t0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--brash", default=os.path.join(ROOT, "build", "apps", "brash"))
    ap.add_argument("--out", default=os.path.join(ROOT, "apps", "scenes", "runs", "calibration_fracture"))
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args()
    cases = [(0.4, 25.0)] if a.quick else [(0.2, 25.0), (0.4, 25.0), (0.8, 25.0), (1.6, 25.0), (0.4, 50.0)]
    print("| W (m) | layers | G_f (J/m²) | F_max (N) | K_Q (MPa√m) | K_Q / K_LEFM | work of fracture (J/m²) "
          "| bond fracture / lattice G | wall (s) |")
    print("|" + "---|" * 9)
    fit = []
    for depth, g_f in cases:
        c, _, wall = run(a.brash, os.path.join(a.out, f"W{depth}_G{g_f:g}"), depth, g_f)
        _, _, g_lat, k_lefm = lattice_closed_forms(g_f)
        if not c["failed"]:
            print(f"(W = {depth} m, G_f = {g_f}: the beam did not break through within the run)")
        print(f"| {depth} | {int(round(depth / (2 * R)))} | {g_f:g} | {c['peak_force']:.4g} "
              f"| {c['fracture_toughness'] / 1e6:.4g} | {c['fracture_toughness'] / k_lefm:.3f} "
              f"| {c['work_of_fracture']:.4g} | {c['fracture_energy'] / g_lat:.4f} | {wall:.0f} |")
        if g_f == 25.0:
            fit.append((depth, c["fracture_toughness"]))
    e, g_xz, g_lat, k_lefm = lattice_closed_forms(25.0)
    print(f"\nLattice (G_f = 25 J/m²): E = {e / 1e9:.4g} GPa, G_xz = {g_xz / 1e9:.4g} GPa, "
          f"G = {g_lat:.4g} J/m², K_LEFM = {k_lefm / 1e6:.4g} MPa√m")
    if len(fit) >= 2:
        # 1/K² = b0 + b1/W (least squares): K_inf = 1/sqrt(b0), W0 = b1/b0.
        xs = [1.0 / w for w, _ in fit]
        ys = [1.0 / k ** 2 for _, k in fit]
        n = len(xs)
        mx, my = sum(xs) / n, sum(ys) / n
        b1 = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
        b0 = my - b1 * mx
        k_inf = 1.0 / math.sqrt(b0)
        print(f"Size-effect fit over W = {', '.join(str(w) for w, _ in fit)} m: K_inf = {k_inf / 1e6:.4g} MPa√m "
              f"({k_inf / k_lefm:.3f} x K_LEFM), W0 = {b1 / b0:.3g} m")


if __name__ == "__main__":
    main()
