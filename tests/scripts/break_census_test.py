#!/usr/bin/python3
"""scripts/break_census.py on a synthetic history: breaks placed at known distances from a 2 m
cylinder's skin and heights about a 0.2 m sheet (two layers, R = 0.05 m) give the known shares."""
import importlib.util
import os
import sys
import tempfile

import h5py
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location("break_census", os.path.join(here, "../../scripts/break_census.py"))
bc = importlib.util.module_from_spec(spec)
spec.loader.exec_module(bc)

SCENE = '[water]\ndensity = 1000.0\nlevel = 0.0\n\n[[ice]]\nlayers = 2\n'
with tempfile.TemporaryDirectory() as d:
    # t, x, y, z, mode; the sheet spans z = -0.18 .. 0.02 (density 900 of water's 1000).
    ev = np.array([
        [1.0, -1.05, 0.0, -0.1, 3],   # 0.5 diameter from the skin, in plane
        [2.0, 0.0, 1.15, -0.1, 1],    # 1.5 diameters
        [3.0, -1.5, 0.0, -0.1, 1],    # 5 diameters, in plane
        [4.0, -3.0, 0.0, 0.2, 1],     # 20 diameters, above the sheet's top + R
        [5.0, -3.0, 0.0, -0.25, 2],   # 20 diameters, below its bottom − R
    ])
    with h5py.File(os.path.join(d, "history.h5"), "w") as f:
        f.create_dataset("bonds/events", data=ev)
        f.attrs["scene"] = SCENE
        f.attrs["structure_outer_diameter"] = 2.0
        f.attrs["ice_thickness"] = 0.2
        f.attrs["ice_density"] = 900.0
    events, dist, oop = bc.census(d, 0.0, np.inf)
    assert len(events) == 5
    assert np.allclose(dist, [0.5, 1.5, 5.0, 20.0, 20.0]), dist
    assert list(oop) == [False, False, False, True, True], oop
    events, dist, oop = bc.census(d, 1.5, 4.5)
    assert len(events) == 3 and np.allclose(dist, [1.5, 5.0, 20.0])
print("break_census: ok")
