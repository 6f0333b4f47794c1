"""The reduced rigid-slider model of scripts/stick_slip_estimates.py (point 5): its energy
budget closes in a steady state, it sticks where the Prandtl-Tomlinson parameter says, and the
batch-means rule gives no interval below 10 blocks. Run by ctest (python.reduced_model)."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import stick_slip_estimates as sse  # noqa: E402

CONFIG = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                      "configs", "paper", "reference-16k.toml")


class ReducedModel(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.model = sse.load(CONFIG)

    def test_steady_state_drive_work_equals_damping_loss(self):
        # gamma_dis = 1e5/s relaxes in 10 us, within the 50 us of transient: what the drive puts
        # in per a_CG the damping takes (the interface is conservative at a fixed height).
        r = sse.reduced_run(self.model, 200.0, 1.0, 1e5, passages=200)
        self.assertGreater(r["drive_work_per_a_cg_J"], 0.0)
        self.assertAlmostEqual(r["damping_loss_per_a_cg_J"] / r["drive_work_per_a_cg_J"], 1.0,
                               delta=0.05)
        self.assertGreater(r["stick_fraction"], 0.1)  # eta(200 K) > 1: it sticks and slips
        self.assertGreater(r["drive_cof"], 0.0)
        # Eq. (13) on a rigid slider's lowest layer: -(1 - N_f/N) of the drive's force.
        ratio = r["ratio_of_means_cof"] / r["drive_cof"]
        self.assertLess(ratio, 0.0)

    def test_drive_cof_shares_the_normal_force_of_eq_14(self):
        # Momentum balance over a steady window: the interface takes the drive's mean force, so
        # eq. (13) on the lowest layer is -(1 - N_f/N) of the drive's force; the drive CoF has
        # the same <F_nor> of eq. (14) as eq. (15) (and as the SPH runs' drive CoF).
        r = sse.reduced_run(self.model, 200.0, 0.316, 1e6, passages=100)
        expected = -(1.0 - self.model.n_f / self.model.n)
        self.assertAlmostEqual(r["ratio_of_means_cof"] / r["drive_cof"], expected, delta=0.01)
        self.assertGreater(r["interface_normal_N"], r["mean_F_nor_N"])

    def test_below_the_pt_boundary_it_slides_smoothly(self):
        # k_x = 0.2 K: eta far below 1, no stick at 10 m/s.
        r = sse.reduced_run(self.model, 0.2, 10.0, 1e5, passages=50)
        self.assertEqual(r["stick_fraction"], 0.0)

    def test_batch_interval_needs_ten_blocks(self):
        mean, ci, blocks = sse.batch_interval([1.0, 2.0] * 4)
        self.assertEqual(blocks, 8)
        self.assertIsNone(ci)
        mean, ci, blocks = sse.batch_interval([1.0, 3.0] * 10)
        self.assertEqual(blocks, 20)
        self.assertAlmostEqual(mean, 2.0)
        # Anticorrelated units: tau = 1/2, blocks of one; t(19) s / sqrt(20), s = sqrt(20/19).
        self.assertAlmostEqual(ci, 2.093024054 * math.sqrt(20.0 / 19.0) / math.sqrt(20.0), places=6)

    def test_ratio_interval_is_the_ratio_estimator(self):
        # y = 0.3 x: zero residuals, a zero-width interval; y = 0.3 x + e_b, e = +-d alternating
        # per unit (anticorrelated: blocks of one), x = 2: t(19) d sqrt(20/19) / (sqrt(20) 2).
        x = [2.0 + math.sin(0.37 * i) for i in range(40)]
        ratio, ci, blocks = sse.ratio_interval([0.3 * v for v in x], x)
        self.assertAlmostEqual(ratio, 0.3, places=14)
        self.assertAlmostEqual(ci, 0.0, places=14)
        d = 0.01
        ratio, ci, blocks = sse.ratio_interval([0.6 + (d if i % 2 else -d) for i in range(20)],
                                               [2.0] * 20)
        self.assertEqual(blocks, 20)
        self.assertAlmostEqual(ratio, 0.3, places=14)
        self.assertAlmostEqual(ci, 2.093024054 * d * math.sqrt(20 / 19) / (math.sqrt(20) * 2.0),
                               places=8)
        # A denominator whose interval holds zero: no interval.
        ratio, ci, blocks = sse.ratio_interval([1.0, 1.2] * 10, [1.0, -0.9] * 10)
        self.assertIsNone(ci)

    def test_reduced_ratio_of_means_has_an_interval_where_it_sticks(self):
        r = sse.reduced_run(self.model, 200.0, 1.0, 1e6, passages=200)
        self.assertIsNotNone(r["ratio_of_means_cof_ci95"])
        self.assertLess(r["ratio_of_means_cof"] + r["ratio_of_means_cof_ci95"], 0.0)


if __name__ == "__main__":
    unittest.main()
