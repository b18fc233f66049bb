"""The Python module `brash` (python/brash, docs/python.md), run by ctest as python.pytest with
PYTHONPATH=build/python and BRASH=build/apps/brash:
- a scene stepped from Python writes the CLI's history bit for bit (every dataset, every root
  attribute but the wall time), and its summary.json the same statistics;
- the state is seen without copies (views that share the system's memory, read-only);
- errors are the program's, as exceptions with its exit codes (an unknown key named, with its
  "did you mean", the bad override not kept);
- History and stats give the numbers of the files and of `brash stats --json`;
- README.md's Python section runs as written.
"""
import json
import os
import re
import subprocess

import numpy as np
import pytest

import brash

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BRASH = os.environ.get("BRASH", os.path.join(ROOT, "build", "apps", "brash"))
PILE = os.path.join(ROOT, "apps", "scenes", "broken_ice_pile.toml")
SHORT = ["run.duration=0.3", "output.vtk_interval=0"]


def cli(*args):
    r = subprocess.run([BRASH, *args], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout


def short_pile():
    scene = brash.Scene.load(PILE)
    for o in SHORT:
        key, value = o.split("=")
        scene.set(key, float(value))
    return scene


def test_check_set_and_errors(tmp_path):
    scene = brash.Scene.load(PILE)
    info = scene.check()
    assert info["particles"] == 358 and info["structure"]["triangles"] > 0
    assert info["dt"] > 0 and info["dt"] <= info["dt_crit"]
    scene.set("water.current", [0.1, 0.0, 0.0])
    assert "current = [ 0.10000000000000001, 0.0, 0.0 ]" in scene.resolved
    with pytest.raises(brash.InputError) as e:
        scene.set("materials.ice.restitusion", 0.5)
    assert e.value.exit_code == 2
    assert "materials.ice.restitusion: unknown key (did you mean materials.ice.restitution?)" in str(e.value)
    assert scene.overrides == ["water.current=[0.10000000000000001, 0.0, 0.0]"], "the bad override is not kept"
    with pytest.raises(brash.InputError):
        brash.Scene.load(tmp_path / "missing.toml")
    assert issubclass(brash.InstabilityError, brash.Error) and brash.InstabilityError.exit_code == 3
    assert brash.OutputError.exit_code == 4


def test_stepping_from_python_matches_the_cli_bit_for_bit(tmp_path):
    import h5py
    a, b = tmp_path / "cli", tmp_path / "python"
    cli("run", PILE, *sum((["--set", o] for o in SHORT), []), "-o", str(a))
    sim = short_pile().simulation(b)
    made = 0
    while not sim.done:
        made += sim.step(37)  # chunks that cut history intervals and structure steps
    assert made == sim.n_steps and sim.step_count == sim.n_steps
    assert sim.ice_impulse[0] > 0, "the ice reached the pile"
    summary = sim.close()
    with h5py.File(a / "history.h5", "r") as fa, h5py.File(b / "history.h5", "r") as fb:
        names = []
        fa.visititems(lambda n, o: names.append(n) if hasattr(o, "shape") else None)
        assert len(names) >= 10
        for n in names:
            assert np.array_equal(fa[n][()], fb[n][()]), n
        for k, v in fa.attrs.items():
            if k != "wall_time":
                assert np.array_equal(v, fb.attrs[k]), k
    with open(a / "summary.json") as f:
        assert json.load(f)["ice_load_statistics"] == summary["ice_load_statistics"]


def test_state_is_seen_without_copies():
    sim = short_pile().simulation(os.path.join(os.environ.get("BRASH_TEST_TMP", "/tmp"), "brash_py_views"))
    sim.step(20)
    x, v, f, ids = sim.positions, sim.velocities, sim.forces, sim.ids
    assert x.shape == (358, 3) and v.shape == (358, 3) and f.shape == (358, 3) and ids.shape == (358,)
    assert np.shares_memory(x, sim.positions), "a view of the system's positions, not a copy"
    assert not x.flags.writeable
    with pytest.raises(ValueError):
        x[0, 0] = 1.0
    before = x[0].copy()
    sim.step(50)
    assert not np.array_equal(sim.positions[sim.ids == ids[0]][0], before), "the views follow the system"
    assert sorted(sim.ids.tolist()) == list(range(358))
    u = sim.structure_displacement
    assert u.shape[1] == 6 and np.isfinite(u).all()
    assert sim.load_statistics()["x"]["window"] >= 0.0


def test_run_reports_progress_and_history_and_stats_match_the_cli(tmp_path):
    calls = []
    summary = short_pile().run(tmp_path / "run", threads=1, progress=lambda t, s, n: calls.append((t, s, n)))
    assert len(calls) >= 10 and calls[-1][1] == calls[-1][2]
    assert all(b[1] > a[1] for a, b in zip(calls, calls[1:]))
    h = brash.History(tmp_path / "run")
    force = h["/ice_load/force"]
    assert force.units == "N" and force.shape == (len(h.time), 3) and h.units("/time") == "s"
    assert "/ice_load/force" in h.names() and h.attrs["n_particles"] == 358
    ours = brash.stats(tmp_path / "run")
    theirs = json.loads(cli("stats", str(tmp_path / "run" / "history.h5"), "--json"))
    assert ours == theirs
    assert summary["ice_load_statistics"]["x"]["maximum"] == theirs["x"]["maximum"]
    assert brash.stats(tmp_path / "run", t_from=0.0, threshold=0.2)["peak_threshold"] == 0.2


def test_readme_python_section_runs(tmp_path):
    with open(os.path.join(ROOT, "README.md")) as f:
        text = f.read()
    section = text[text.index("## Python"):]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        exec(compile(code, "README.md", "exec"), {})
    finally:
        os.chdir(cwd)
