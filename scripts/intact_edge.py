#!/usr/bin/python3
"""How much loose ice lies between a cylinder and the intact edge of a level sheet (issue 30's target:
under 0.5 m on average), from a run's VTK frames.

Usage: scripts/intact_edge.py RUN_DIR [--min-faces 3] [--from T]

For each frame after T (default: the run's output.spin_up) the sheet is the lattice cells with at
least --min-faces bonded faces (the particles' `bonded_faces`: a cell joined to three neighbours
belongs to the sheet, a loose pair or a crushed cell does not). Across the cylinder's width
(|y| < D/2, upstream of its axis) in bins of one cell (2R), the gap is the distance from the skin to
the nearest sheet cell's face, |x_c| − √((D/2)² − y²) − R along the drift for the cell of the bin
nearest the skin; a bin with no sheet cell within 5 m counts 5 m. Prints per frame the mean gap and
the share of bins whose sheet is within one cell of the skin, then their means over the frames.
Needs the run's vtk/particles_*.vtu (output.vtk_interval > 0) and history.h5 (D, spin-up, times);
frames of builds before `bonded_faces` take each particle's intact bonds from vtk/bonds_*.vtu.
"""
import argparse
import glob
import math
import os
import xml.etree.ElementTree as ET

import h5py
import numpy as np


def frame_times(run):
    """(time, file) of the particle frames, from vtk/particles.pvd."""
    root = ET.parse(os.path.join(run, "vtk", "particles.pvd")).getroot()
    return [(float(d.get("timestep")), os.path.join(run, "vtk", d.get("file"))) for d in root.iter("DataSet")]


def read_frame(path):
    import vtk  # noqa: E402 (Debian's python3-vtk9)
    from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    g = reader.GetOutput()
    pd = g.GetPointData()
    x = vtk_to_numpy(g.GetPoints().GetData())
    faces = pd.GetArray("bonded_faces")
    if faces is not None:
        return x, vtk_to_numpy(pd.GetArray("radius")), vtk_to_numpy(faces)
    # A frame of a build before bonded_faces: count each particle's intact bonds in the bonds frame of
    # the same number, whose points are the particles' centres in the same order.
    bonds_path = path.replace("particles_", "bonds_")
    if not os.path.exists(bonds_path):
        raise SystemExit(f"{path}: no bonded_faces array and no {bonds_path}")
    br = vtk.vtkXMLUnstructuredGridReader()
    br.SetFileName(bonds_path)
    br.Update()
    b = br.GetOutput()
    bx = vtk_to_numpy(b.GetPoints().GetData())
    if bx.shape != x.shape or not np.array_equal(bx, x):
        raise SystemExit(f"{bonds_path}: its points are not the particles of {path}")
    broken = vtk_to_numpy(b.GetCellData().GetArray("broken"))
    conn = vtk_to_numpy(b.GetCells().GetConnectivityArray()).reshape(-1, 2)
    count = np.zeros(len(x))
    for k in (0, 1):
        np.add.at(count, conn[broken == 0, k], 1.0)
    return x, vtk_to_numpy(pd.GetArray("radius")), count


def gaps(x, radius, faces, half_width, min_faces, far=5.0):
    """Per bin across the cylinder's width: the gap from the skin to the sheet's nearest cell face."""
    r = float(np.median(radius))
    sheet = (faces >= min_faces) & (x[:, 0] < 0.0) & (np.abs(x[:, 1]) < half_width)
    xs, ys = x[sheet, 0], x[sheet, 1]
    edges = np.arange(-half_width, half_width + 1e-9, 2.0 * r)
    out = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        yc = 0.5 * (lo + hi)
        skin = math.sqrt(max(half_width ** 2 - yc ** 2, 0.0))
        m = (ys >= lo) & (ys < hi)
        gap = far if not m.any() else min(far, max(0.0, float(np.min(-xs[m])) - skin - r))
        out.append(gap)
    return np.array(out), r


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--min-faces", type=int, default=3)
    ap.add_argument("--from", dest="t_from", type=float, default=None)
    a = ap.parse_args()
    with h5py.File(os.path.join(a.run, "history.h5"), "r", swmr=True) as h:
        d = float(h.attrs["structure_outer_diameter"])
        spin_up = float(h.attrs["spin_up"])
    t_from = spin_up if a.t_from is None else a.t_from
    frames = [(t, f) for t, f in frame_times(a.run) if t >= t_from and os.path.exists(f)]
    if not frames:
        raise SystemExit(f"{a.run}: no VTK frame after t = {t_from} s")
    print(f"loose ice between the skin and the intact edge (cells with ≥ {a.min_faces} bonded faces), "
          f"|y| < {d / 2:g} m, after t = {t_from:g} s")
    print("| t (s) | mean gap (m) | bins within a cell of the skin |")
    print("|---|---|---|")
    means, near = [], []
    for t, f in frames:
        g, r = gaps(*read_frame(f), 0.5 * d, a.min_faces)
        means.append(g.mean())
        near.append(np.mean(g <= 2.0 * r))
        print(f"| {t:.2f} | {g.mean():.3f} | {100 * near[-1]:.0f} % |")
    print(f"| mean of {len(frames)} frames | {np.mean(means):.3f} | {100 * np.mean(near):.0f} % |")


if __name__ == "__main__":
    main()
