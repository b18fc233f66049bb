#!/usr/bin/python3
"""Compares two brash history.h5 files (or two directories of runs) bit for bit.

Usage: scripts/compare_histories.py [--added NAME,...] [--skip NAME,...] A B
  A, B: two history.h5 files, or two directories; for directories every */history.h5 under A is
  compared with the file at the same relative path under B.
  --added: root attributes or datasets (as energy/crushing) B may have that A lacks (a version that
  records more); every attribute and dataset A has must still be equal.
  --skip: root attributes not compared (the resolved `scene` of a version whose schema gained keys:
  its text lists their defaults).

Every dataset's shape, type and bytes, every dataset attribute and every root attribute except
`wall_time` (the run's own wall clock) must be equal. Prints one line per file pair and exits 1 on
any difference, naming the first differing dataset and the largest absolute difference.
"""
import pathlib
import sys

import h5py
import numpy as np

SKIPPED_ROOT_ATTRIBUTES = {"wall_time"}


def items(f):
    out = {}
    f.visititems(lambda name, obj: out.__setitem__(name, obj) if isinstance(obj, h5py.Dataset) else None)
    return out


ADDED = set()


def attrs_equal(a, b, skip=(), added=()):
    ka = set(a.keys()) - set(skip)
    kb = set(b.keys()) - set(skip) - (set(added) - set(a.keys()))
    if ka != kb:
        return f"attributes differ: {sorted(ka ^ kb)}"
    for k in ka:
        va, vb = a[k], b[k]
        if isinstance(va, np.ndarray) or isinstance(vb, np.ndarray):
            if not np.array_equal(np.asarray(va), np.asarray(vb)):
                return f"attribute {k} differs"
        elif va != vb:
            return f"attribute {k} differs"
    return None


def compare(fa, fb):
    with h5py.File(fa, "r") as a, h5py.File(fb, "r") as b:
        problem = attrs_equal(a.attrs, b.attrs, SKIPPED_ROOT_ATTRIBUTES, ADDED)
        if problem:
            return "root " + problem
        da, db = items(a), items(b)
        kb = set(db) - (ADDED - set(da))
        if set(da) != kb:
            return f"datasets differ: {sorted(set(da) ^ kb)}"
        for name in sorted(da):
            x, y = da[name][()], db[name][()]
            if x.shape != y.shape or x.dtype != y.dtype:
                return f"/{name}: shape or type {x.shape} {x.dtype} against {y.shape} {y.dtype}"
            if x.tobytes() != y.tobytes():
                diff = ""
                if x.dtype.kind == "f":
                    diff = f", largest difference {np.nanmax(np.abs(x - y)):.3e}"
                return f"/{name}: values differ{diff}"
            problem = attrs_equal(da[name].attrs, db[name].attrs)
            if problem:
                return f"/{name}: {problem}"
        return None, len(da)


def main():
    args = sys.argv[1:]
    while len(args) >= 2 and args[0] in ("--added", "--skip"):
        (ADDED if args[0] == "--added" else SKIPPED_ROOT_ATTRIBUTES).update(args[1].split(","))
        args = args[2:]
    if len(args) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    a, b = pathlib.Path(args[0]), pathlib.Path(args[1])
    pairs = [(a, b)] if a.is_file() else [(p, b / p.relative_to(a)) for p in sorted(a.rglob("history.h5"))]
    if not pairs:
        print(f"{a}: no history.h5 found", file=sys.stderr)
        return 2
    failed = 0
    for pa, pb in pairs:
        if not pb.exists():
            print(f"DIFFERENT {pa}: {pb} is missing")
            failed += 1
            continue
        result = compare(pa, pb)
        if isinstance(result, tuple):
            print(f"identical {pa} ({result[1]} datasets)")
        else:
            print(f"DIFFERENT {pa}: {result}")
            failed += 1
    print(f"{len(pairs) - failed} identical, {failed} different")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
