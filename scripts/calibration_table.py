#!/usr/bin/python3
"""Runs the calibration scenes (apps/scenes/calibration_{bending,compression}.toml) over a set of bond
parameters and prints the markdown table of docs/calibration.md: macroscopic Young's modulus,
flexural and compressive strength against the bond parameters, beside the lattice closed forms.

    /usr/bin/python3 scripts/calibration_table.py [--brash build/apps/brash] [--out runs/calibration]
"""
import argparse
import json
import math
import os
import subprocess
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BASE = dict(E=1.27e9, st=0.65e6, sc=2.5e6, c=2.0e6, lam=1.0, n=2)

# (label, changes to the base, --set overrides of both scenes, bending-only overrides)
CASES = [
    ("base", {}, [], []),
    ("E_b x 2", dict(E=2.54e9), ["ice.0.bonds.youngs_modulus=2.54e9"], []),
    ("sigma_t x 2", dict(st=1.3e6), ["ice.0.bonds.tensile_strength=1.3e6"], []),
    ("sigma_c,b x 2", dict(sc=5.0e6), ["ice.0.bonds.compressive_strength=5.0e6"], []),
    ("lambda_b = 0.8", dict(lam=0.8), ["ice.0.bonds.radius_ratio=0.8"], []),
    ("c = 0.01 MPa", dict(c=0.01e6), ["ice.0.bonds.cohesion=0.01e6"], []),
    ("3 layers", dict(n=3), [], ["ice.0.layers=3", "ice.0.region.y=[0.0,0.1]"]),
    ("4 layers", dict(n=4), [], ["ice.0.layers=4", "ice.0.region.y=[0.0,0.1]"]),
]


def run(brash, scene, out, sets):
    args = [brash, "run", os.path.join(ROOT, "apps", "scenes", scene), "-o", out]
    for s in sets:
        args += ["--set", s]
    t0 = time.time()
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)["calibration"], time.time() - t0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--brash", default=os.path.join(ROOT, "build", "apps", "brash"))
    ap.add_argument("--out", default=os.path.join(ROOT, "apps", "scenes", "runs", "calibration"))
    a = ap.parse_args()
    print("| case | E_b (GPa) | σ_t (MPa) | σ_c,b (MPa) | c (MPa) | λ_b | layers | E bending (GPa) | E bending lattice (GPa) "
          "| E compression (GPa) | σ_f (MPa) | σ_f lattice (MPa) | σ_c (MPa) | σ_c lattice (MPa) | wall (s) |")
    print("|" + "---|" * 16)
    for label, change, sets, bend_sets in CASES:
        p = dict(BASE, **change)
        slug = label.replace(" ", "_").replace(",", "").replace("=", "")
        b, tb = run(a.brash, "calibration_bending.toml", os.path.join(a.out, "bending_" + slug), sets + bend_sets)
        comp = None
        if not bend_sets:
            comp, tc = run(a.brash, "calibration_compression.toml", os.path.join(a.out, "compression_" + slug), sets)
        else:
            tc = 0.0
        n, lam = p["n"], p["lam"]
        R = 0.2 / (2 * n)
        # Lattice beam (docs/calibration.md): E = (π/4)·λ²·E_b·[(n² − 1) + 3λ²/4]/n²; the bottom bond beside the
        # loaded column reaches σ_t at σ_f = σ_t·(E/E_b)·(h/2)/(R·(n − 1 + λ)) / (1 − 2R/S).
        e_lat = math.pi / 4 * lam * lam * p["E"] * ((n * n - 1) + 0.75 * lam * lam) / (n * n)
        flex = p["st"] * e_lat / p["E"] * (n * R) / (R * (n - 1 + lam)) / (1 - 2 * R / b["span"])
        sc_lat = math.pi * lam * lam / 4 * p["sc"]
        fmt = lambda v: "%.3g" % v
        print("| %s | %s | %s | %s | %s | %s | %d | %s | %s | %s | %s%s | %s | %s | %s | %.1f |" % (
            label, fmt(p["E"] / 1e9), fmt(p["st"] / 1e6), fmt(p["sc"] / 1e6), fmt(p["c"] / 1e6), fmt(lam), n,
            fmt(b["youngs_modulus"] / 1e9), fmt(e_lat / 1e9), fmt(comp["youngs_modulus"] / 1e9) if comp else "–",
            fmt(b["flexural_strength"] / 1e6), "" if b["failed"] else " (no failure)",
            fmt(flex / 1e6),
            fmt(comp["compressive_strength"] / 1e6) if comp else "–", fmt(sc_lat / 1e6) if comp else "–", tb + tc))


if __name__ == "__main__":
    main()
