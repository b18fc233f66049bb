"""Helpers the study scripts share (scripts/accuracy_tables.py, scripts/study_*.py)."""
import csv
import json
import math
import os
import subprocess

# Student t(0.975, ν) for ν = 1 … 30 (Abramowitz & Stegun, Table 26.10), as
# apps/src/analysis/study_statistics.cpp has it; beyond 30 the same Cornish–Fisher series.
T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
        2.201, 2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
        2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


def t975(n):
    """t(0.975, n − 1) for n ≥ 2 values, as brash study computes it."""
    v = n - 1
    if v <= len(T975):
        return T975[v - 1]
    z = 1.959964
    return z + (z ** 3 + z) / (4 * v) + (5 * z ** 5 + 16 * z ** 3 + 3 * z) / (96 * v * v)


def read_csv(path):
    """Rows of a study.csv / runs.csv as dicts."""
    with open(path) as f:
        return list(csv.DictReader(f))


def mean_ci(values):
    """Mean and 95 % Student-t half-width t(0.975, n−1)·s/√n (nan for one value), as brash study."""
    x = [float(v) for v in values]
    m = sum(x) / len(x)
    if len(x) < 2:
        return m, float("nan")
    sd = math.sqrt(sum((v - m) ** 2 for v in x) / (len(x) - 1))
    return m, t975(len(x)) * sd / math.sqrt(len(x))


def brash_binary():
    """The brash program: $BRASH, else this checkout's build/apps/brash."""
    here = os.path.dirname(os.path.abspath(__file__))
    return os.environ.get("BRASH") or os.path.join(here, "..", "build", "apps", "brash")


def brash_stats(run_dir, t_from=None, t_to=None):
    """`brash stats RUN/history.h5 --json` (docs/design/PHYSICS.md §4): the ice-load statistics of a run
    as summary.json holds them, computed now from the stored history (so a study made before a
    change of the statistics reads with today's definitions). Keys per direction: mean (of the peaks),
    significant, maximum, time_mean, peaks, peaks_per_minute, loaded_fraction, threshold, window."""
    cmd = [brash_binary(), "stats", os.path.join(run_dir, "history.h5"), "--json"]
    if t_from is not None:
        cmd += ["--from", str(t_from)]
    if t_to is not None:
        cmd += ["--to", str(t_to)]
    return json.loads(subprocess.run(cmd, capture_output=True, text=True, check=True).stdout)


def save_log_x(fig, ax, xlabel, ylabel, path, legend_size=8):
    """The common finish of a load- or response-against-speed figure: log speed axis, grid, PNG."""
    ax.set_xscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=legend_size)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
