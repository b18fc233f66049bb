#!/usr/bin/python3
"""scripts/accuracy_tables.py: the per-setting means and 95 % Student-t half-widths, the cost
columns averaged over the runs that recorded them, and the difference marking (a difference only
beyond the two intervals combined). Closed forms: mean = Σx/n, half-width = t(0.975, n−1)·s/√n
with t(0.975, 1) = 12.706 and t(0.975, 2) = 4.303 (Student's t table)."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import accuracy_tables as at  # noqa: E402

COLS = ["setting", "ice.0.layers", "seed", "Fx_mean", "Fx_significant", "Fx_max", "steps", "particles",
        "wall_time", "particle_steps_per_second"]


def run(layers, seed, mean, sig, mx, wall, rate):
    return dict(zip(COLS, map(str, [0, layers, seed, mean, sig, mx, 1e6, 100, wall, rate])))


class AccuracyTables(unittest.TestCase):
    def setUp(self):
        self.runs = [
            run(1, 1, 70.0, 1500.0, 4000.0, 100.0, 2e6),
            run(1, 2, 80.0, 1520.0, 4100.0, 120.0, 3e6),
            run(1, 3, 75.0, 1510.0, 4200.0, 110.0, 2.5e6),
            run(2, 1, 90.0, 3000.0, 4150.0, float("nan"), float("nan")),  # cost not recorded
            run(2, 2, 100.0, 3010.0, 4050.0, 400.0, 4e6),
        ]
        self.rows = at.aggregate(self.runs, "ice.0.layers")

    def test_mean_and_half_width_are_student_t(self):
        one = self.rows[0]
        self.assertEqual(one["seeds"], "3")
        self.assertAlmostEqual(float(one["Fx_mean"]), 75.0, places=12)
        sd = math.sqrt(((70 - 75) ** 2 + (80 - 75) ** 2 + 0.0) / 2)
        self.assertAlmostEqual(float(one["Fx_mean_ci95"]), 4.303 * sd / math.sqrt(3), places=12)
        two = self.rows[1]
        self.assertAlmostEqual(float(two["Fx_mean_ci95"]), 12.706 * math.sqrt(50.0) / math.sqrt(2), places=12)

    def test_cost_columns_average_the_runs_that_recorded_them(self):
        two = self.rows[1]
        self.assertEqual(float(two["wall_time"]), 400.0)
        self.assertEqual(two["wall_time_n"], "1")
        text = at.table("layers", self.rows, "ice.0.layers", "max", "layers")
        line = [ln for ln in text.split("\n") if ln.startswith("| 2 |")][0]
        self.assertIn("400 (1 of 2 seeds)", line)
        self.assertIn("4e+06 (1 of 2 seeds)", line)
        line1 = [ln for ln in text.split("\n") if ln.startswith("| 1 |")][0]
        self.assertNotIn("of 3 seeds", line1)  # every run recorded its cost
        self.assertIn("| 110 |", line1)

    def test_all_costs_missing_stay_nan(self):
        rows = at.aggregate([run(4, 1, 1.0, 2.0, 3.0, float("nan"), float("nan"))], "ice.0.layers")
        self.assertTrue(math.isnan(float(rows[0]["wall_time"])))

    def test_difference_only_beyond_the_combined_intervals(self):
        # The reference is the 3-seed row (layers = 1): the finer 2-layer row has two seeds only.
        text = at.table("layers", self.rows, "ice.0.layers", "max", "layers")
        line1 = [ln for ln in text.split("\n") if ln.startswith("| 1 |")][0]
        self.assertIn("(reference)", line1)
        line2 = [ln for ln in text.split("\n") if ln.startswith("| 2 |")][0]
        # Significant load: 3,005 ± 64 (two seeds) against 1,510 ± 25: a difference, +99 %.
        self.assertIn("(**+99 %**)", line2)
        # Mean: 95 ± 64 against 75 ± 12: inside the combined interval.
        self.assertIn("95 ± 64 (≈)", line2)

    def test_two_seeds_are_the_reference_where_no_setting_has_three(self):
        rows = at.aggregate(self.runs[1:], "ice.0.layers")  # layers = 1 now has two seeds
        text = at.table("layers", rows, "ice.0.layers", "max", "layers")
        line2 = [ln for ln in text.split("\n") if ln.startswith("| 2 |")][0]
        self.assertIn("(finest)", line2)


if __name__ == "__main__":
    unittest.main()
