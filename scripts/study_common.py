"""Helpers the study scripts share (scripts/accuracy_tables.py, scripts/study_*.py)."""
import csv
import math

# Student t(0.975, n − 1) for n = 2 … 11 seeds; more seeds use the last value (slightly wide).
T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228]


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
    return m, T975[min(len(x) - 2, len(T975) - 1)] * sd / math.sqrt(len(x))


def save_log_x(fig, ax, xlabel, ylabel, path, legend_size=8):
    """The common finish of a load- or response-against-speed figure: log speed axis, grid, PNG."""
    ax.set_xscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=legend_size)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
