"""brash from Python: scenes, runs stepped under control, histories and their statistics.

    import brash
    scene = brash.Scene.load("apps/scenes/broken_ice_pile.toml")
    scene.set("water.current", [0.1, 0.0, 0.0])
    info = scene.check()                      # the resolved scene, counts, time step, estimates
    summary = scene.run("runs/pile", threads=2, progress=lambda t, step, n: None)
    sim = scene.simulation("runs/pile_stepped")
    sim.step(1000); sim.positions             # (N, 3) NumPy views of the state, no copies
    h = brash.History("runs/pile/history.h5"); h["/ice_load/force"], h.units("/ice_load/force")
    brash.stats("runs/pile/history.h5")       # the numbers of `brash stats --json`

Runs go through the program's own run loop, so their outputs (history.h5, summary.json, VTK,
checkpoints) are those of `brash run`, bit for bit. Errors are brash.Error subclasses carrying the
program's exit code: InputError (2), InstabilityError (3), OutputError (4). docs/python.md.
"""
import json
import os

import numpy as np

from ._brash import Error, InputError, InstabilityError, OutputError, Session, version
from . import _brash

__all__ = ["Scene", "Simulation", "History", "Series", "stats", "Error", "InputError", "InstabilityError",
           "OutputError", "version"]
__version__ = version


class Scene:
    """A scene file with --set overrides; every change is validated at once (InputError naming the key)."""

    def __init__(self, path, overrides=()):
        self.path = os.fspath(path)
        self.overrides = list(overrides)
        self._read()

    @classmethod
    def load(cls, path):
        return cls(path)

    def _read(self):
        d = _brash.read_scene(self.path, self.overrides)
        self.resolved, self.unused_keys = d["resolved"], d["unused_keys"]

    def set(self, key, value):
        """As `--set KEY=VALUE`: value a bool, number, string, list (or array) or dict (inline table)."""
        override = f"{key}={_brash.toml_value(value)}"
        self.overrides.append(override)
        try:
            self._read()
        except Exception:
            self.overrides.pop()
            raise
        return self

    def check(self, force_dt=False):
        """What `brash check` reports, as a dict: resolved scene, counts, dt and its estimates, steps."""
        return _brash.check(self.path, self.overrides, force_dt)

    def simulation(self, out_dir=None, threads=None, force_dt=False):
        """A run opened for stepping from Python (its outputs go to out_dir, else output.dir)."""
        return Simulation(self, out_dir, threads, force_dt)

    def run(self, out_dir=None, threads=None, progress=None, force_dt=False, chunk=None):
        """Runs the scene to its end as `brash run` does and returns summary.json as a dict.
        progress(time, step, n_steps) is called about every 1 % of the run."""
        sim = self.simulation(out_dir, threads, force_dt)
        chunk = chunk or max(1, sim.n_steps // 100)
        while not sim.done:
            sim.step(chunk)
            if progress is not None:
                progress(sim.time, sim.step_count, sim.n_steps)
        return sim.close()


class Simulation:
    """A run under control: step(n), the state as read-only NumPy views (valid until the next step:
    a neighbour rebuild reorders the particles, whose ids are `ids`), the ice load so far; close()
    writes summary.json. Stepped to its end it leaves the outputs `brash run` leaves."""

    def __init__(self, scene, out_dir=None, threads=None, force_dt=False):
        self.scene = scene
        self._s = Session(scene.path, scene.overrides, None if out_dir is None else os.fspath(out_dir),
                          -1 if threads is None else int(threads), bool(force_dt))
        self._closed = None

    def step(self, n=1):
        """Up to n steps, stopping at the end of run.duration (n < 0: to the end); returns the steps made."""
        return self._s.step(int(n))

    def close(self):
        """Closes the history, writes summary.json (as at the end of `brash run`); returns it as a dict."""
        if self._closed is None:
            report = self._s.finish()
            with open(report["summary"]) as f:
                self._closed = json.load(f)
        return self._closed

    def load_statistics(self, t_from=None):
        """The ice-load statistics of the history so far (after output.spin_up unless t_from)."""
        return json.loads(self._s.load_statistics(t_from))

    def __getattr__(self, name):  # time, step_count, n_steps, dt, done, output_dir, ids, positions, ...
        if name == "_s":
            raise AttributeError(name)
        return getattr(self._s, name)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        if exc[0] is None:
            self.close()
        return False


class Series(np.ndarray):
    """A history dataset: a NumPy array with its `units` (the dataset's units attribute)."""

    def __new__(cls, values, units):
        obj = np.asarray(values).view(cls)
        obj.units = units
        return obj

    def __array_finalize__(self, obj):
        self.units = getattr(obj, "units", "")


class History:
    """A run's history.h5 (docs/design/INTERFACE.md "Outputs"): h[name] is a Series (values and units),
    h.names() the datasets, h.attrs the root attributes (scene, dt, n_particles, ...)."""

    def __init__(self, path):
        import h5py  # Debian's python3-h5py
        self.path = os.fspath(path)
        if os.path.isdir(self.path):
            self.path = os.path.join(self.path, "history.h5")
        self._f = h5py.File(self.path, "r")
        self.attrs = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in self._f.attrs.items()}

    def names(self):
        out = []
        self._f.visititems(lambda n, o: out.append("/" + n) if hasattr(o, "shape") else None)
        return out

    def __getitem__(self, name):
        d = self._f[name]
        units = d.attrs.get("units", "")
        return Series(d[()], units.decode() if isinstance(units, bytes) else str(units))

    def units(self, name):
        return self[name].units

    @property
    def time(self):
        return self["/time"]

    def close(self):
        self._f.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


def stats(history, t_from=None, t_to=None, threshold=None):
    """The ice-load statistics of a run (docs/design/PHYSICS.md §4), the dict `brash stats --json` prints:
    per direction mean (of the peaks), significant, maximum, time_mean, peaks, ... (RUN_DIR or history.h5)."""
    path = os.fspath(history)
    if os.path.isdir(path):
        path = os.path.join(path, "history.h5")
    return json.loads(_brash.stats_json(path, t_from, t_to, threshold))
