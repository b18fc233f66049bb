#!/usr/bin/python3
"""The bench_dem bed (tests/benchmarks/bench_dem.cpp) as a LAMMPS data file: two layers of spheres,
d = 0.1 m, rho = 910 kg/m3, on a square lattice of side round(sqrt(n/2)), random velocities
uniform in +-0.05 m/s per component. Prints the side length L (m).
    bed_data.py PARTICLES OUT.data"""
import sys

import numpy as np

n, out = int(sys.argv[1]), sys.argv[2]
d = 0.1
r = 0.5 * d
side = int(round((n / 2.0) ** 0.5))
L = d * side
N = 2 * side * side
rng = np.random.default_rng(2024)
with open(out, "w") as f:
    f.write(f"bench_dem bed, {N} spheres\n\n{N} atoms\n1 atom types\n\n")
    f.write(f"0 {L} xlo xhi\n0 {L} ylo yhi\n0 0.4 zlo zhi\n\nAtoms # sphere\n\n")
    k = 0
    for z in range(2):
        for j in range(side):
            for i in range(side):
                k += 1
                f.write(f"{k} 1 {d} 910 {r + d * i} {r + d * j} {r + d * z}\n")
    f.write("\nVelocities\n\n")
    v = rng.uniform(-0.05, 0.05, size=(N, 3))
    for k in range(N):
        f.write(f"{k + 1} {v[k, 0]} {v[k, 1]} {v[k, 2]} 0 0 0\n")
print(L)
