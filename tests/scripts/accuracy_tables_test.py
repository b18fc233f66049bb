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

COLS = ["setting", "ice.0.layers", "seed", "Fx_time_mean", "Fx_significant_upcrossing", "Fx_max", "steps", "particles",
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
        self.assertAlmostEqual(float(one["Fx_time_mean"]), 75.0, places=12)
        sd = math.sqrt(((70 - 75) ** 2 + (80 - 75) ** 2 + 0.0) / 2)
        self.assertAlmostEqual(float(one["Fx_time_mean_ci95"]), 4.303 * sd / math.sqrt(3), places=12)
        two = self.rows[1]
        self.assertAlmostEqual(float(two["Fx_time_mean_ci95"]), 12.706 * math.sqrt(50.0) / math.sqrt(2), places=12)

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

    def test_t_quantiles_are_the_table_and_its_series(self):
        # Student's t(0.975, ν): 2.179 at ν = 12 (table), 2.0227 at ν = 39 and 1.9840 at ν = 100
        # (the series beyond the table; the exact values to 4 decimals, Abramowitz & Stegun 26.7.5).
        self.assertEqual(at.t975(13), 2.179)
        self.assertAlmostEqual(at.t975(40), 2.0227, delta=1e-4)
        self.assertAlmostEqual(at.t975(101), 1.9840, delta=1e-4)

    def test_pooling_a_study_row_equals_aggregating_all_its_runs(self):
        # Identity: a row aggregated from seeds 1-3, pooled with seeds 4 and 5, gives the mean and
        # half-width of the five runs aggregated at once (Σx and Σx² recovered from m and h).
        runs = [run(1, k + 1, 70.0 + 3 * k * k, 1500.0 - 7 * k, 4000.0 + 50 * k, 100.0 + k, 2e6) for k in range(5)]
        runs[4]["wall_time"] = "nan"  # cost not recorded by one run
        row = at.aggregate(runs[:3], "ice.0.layers")[0]
        pooled = at.pool(row, runs[3:], "ice.0.layers")
        every = at.aggregate(runs, "ice.0.layers")[0]
        self.assertEqual(pooled["seeds"], "5")
        for col in ("Fx_time_mean", "Fx_significant_upcrossing", "Fx_max"):
            self.assertAlmostEqual(float(pooled[col]), float(every[col]), places=9)
            self.assertAlmostEqual(float(pooled[col + "_ci95"]), float(every[col + "_ci95"]), places=9)
        self.assertAlmostEqual(float(pooled["wall_time"]), (100 + 101 + 102 + 103) / 4.0, places=12)
        self.assertEqual(pooled["wall_time_n"], "4")

    def test_merge_pools_new_seeds_and_replaces_shared_ones(self):
        study = at.aggregate(self.runs[:3], "ice.0.layers")  # layers = 1, seeds 1-3
        later = [run(1, 4, 90.0, 1530.0, 4300.0, 100.0, 2e6), run(3, 1, 60.0, 1400.0, 3900.0, 500.0, 1e6)]
        rows, taken = at.merge(study, later, "ice.0.layers")
        self.assertEqual([r["seeds"] for r in rows], ["4", "1"])  # pooled; the new setting appended
        self.assertAlmostEqual(float(rows[0]["Fx_time_mean"]), (70 + 80 + 75 + 90) / 4.0, places=9)
        # Runs that repeat the row's seeds are not pooled (they would count twice): with more
        # seeds they replace the row, with as many or fewer the row stays.
        again = [run(1, k, 50.0, 1500.0, 4000.0, 100.0, 2e6) for k in (1, 2, 3, 4)]
        rows, _ = at.merge(study, again, "ice.0.layers")
        self.assertEqual((rows[0]["seeds"], float(rows[0]["Fx_time_mean"])), ("4", 50.0))
        rows, _ = at.merge(study, again[:2], "ice.0.layers")
        self.assertEqual((rows[0]["seeds"], float(rows[0]["Fx_time_mean"])), ("3", 75.0))


if __name__ == "__main__":
    unittest.main()
