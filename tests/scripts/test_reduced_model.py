"""The reduced rigid-slider model of scripts/stick_slip_estimates.py (points 5 and 6): its energy
budget closes in a steady state, it sticks where the Prandtl-Tomlinson parameter says, the
batch-means rule gives no interval below 10 blocks; the corrugation summed from the two layers'
positions gives the aligned model's numbers for aligned equal lattices, keeps the square
lattice's symmetries, and cancels for turned or mismatched lattices (structural lubricity); the
materials file is read. Run by ctest (python.reduced_model)."""
import copy
import math
import os
import subprocess
import sys
import tomllib
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import stick_slip_estimates as sse  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
CONFIG = os.path.join(ROOT, "configs", "paper", "reference-16k.toml")
PERIODIC = os.path.join(ROOT, "configs", "paper", "periodic-16k.toml")
SCRIPT = os.path.join(ROOT, "scripts", "stick_slip_estimates.py")

# The aligned model's values before the corrugation was summed from the positions (one particle
# over a line of the substrate, times N_f), on reference-16k.toml and periodic-16k.toml alike:
# reduced_run(model, 200.0, 1.0, 1e6, 200) and model.estimates(200.0).
OLD_REDUCED = {
    "kx_over_K": 200.0, "V_m_s": 1.0, "gamma_dis_per_s": 1000000.0,
    "gap_a_cg": 1.113664950018689, "dt_s": 1.3359375000000001e-08, "transient_s": 5.13e-06,
    "passages": 200, "mean_cof": -0.3643027262840539, "mean_cof_ci95": 0.05718643072711256,
    "blocks": 200, "ratio_of_means_cof": -0.3444929763661547,
    "ratio_of_means_cof_ci95": 0.057046787608749865, "ratio_blocks": 200,
    "drive_force_N": 8.525189869151626e-06, "drive_cof": 0.38274789689087874,
    "interface_normal_N": 2.4256186678872836e-05, "mean_F_fri_N": -7.673113440902675e-06,
    "mean_F_nor_N": 2.227364262064686e-05, "stick_fraction": 0.328125,
    "drive_work_per_a_cg_J": 7.289037338124641e-12,
    "damping_loss_per_a_cg_J": 7.284935003830287e-12, "interface_loss_per_a_cg_J": 0.0}
OLD_ESTIMATES_200 = {
    "kx_over_K": 200.0, "launch_force_N": 7.24452733910234e-05,
    "gap_static_a_cg": 1.1382587497439578, "gap_sliding_a_cg": 1.113664950018689,
    "overlap_sliding_a_cg": 0.09400983897059935, "barrier_J": 3.294951475201526e-14,
    "v_ke_m_s": 1.1471651184192075, "v_ke_one_particle_m_s": 3.6276546265014735,
    "eta": 1.6883436455818674, "eta_plus": 2.9820362092697486,
    "eta_one_particle": 1.9181874694035357e-05}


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


class AlignedEqualsTheOldModel(unittest.TestCase):
    def check(self, new, old):
        for key, value in old.items():
            if isinstance(value, float) and value != 0.0:
                self.assertAlmostEqual(new[key] / value, 1.0, delta=1e-9, msg=key)
            else:
                self.assertEqual(new[key], value, msg=key)

    def test_reference_and_periodic_tracks(self):
        for path in (CONFIG, PERIODIC):
            model = sse.load(path)
            self.assertEqual((model.n_f, model.n), (400, 4000))
            self.check(sse.reduced_run(model, 200.0, 1.0, 1e6, 200), OLD_REDUCED)
            e = model.estimates(200.0)
            self.check(e, OLD_ESTIMATES_200)
            self.assertAlmostEqual(e["barrier_layer_J"] / (400 * OLD_ESTIMATES_200["barrier_J"]),
                                   1.0, delta=1e-9)


class StructuralLubricity(unittest.TestCase):
    """The corrugation of the 20 x 20 lowest layer over the 60 x 20 top layer of periodic-16k."""

    @classmethod
    def setUpClass(cls):
        with open(PERIODIC, "rb") as f:
            cls.config = tomllib.load(f)
        cls.aligned = cls.model()
        cls.g0 = cls.aligned.equilibrium_gap(200.0)
        cls.X = cls.aligned.phases(1025)
        cls.U0, cls.F0, cls.Z0 = cls.aligned.corrugation(200.0, cls.X, cls.g0)
        cls.amp0 = 0.5 * np.ptp(cls.F0)

    @classmethod
    def model(cls, theta=0.0, slider_um=None, **slider):
        cfg = copy.deepcopy(cls.config)
        cfg["slider"] = dict(slider, lattice_angle_deg=theta)
        if slider_um is not None:
            cfg["model"]["slider_um"] = slider_um
        return sse.Model(cfg)

    def own_amplitude(self, model):
        return model.fx_amplitude(200.0, model.equilibrium_gap(200.0))

    def test_quarter_turn_of_a_square_slider_changes_nothing(self):
        m = self.model(90.0, slider_um=[17.1, 17.1, 8.55])
        self.assertEqual(m.n_f, 400)
        U, F, Z = m.corrugation(200.0, self.X, self.g0)
        for new, old in ((U, self.U0), (F, self.F0), (Z, self.Z0)):
            self.assertLess(np.abs(new - old).max(), 1e-9 * np.abs(old).max())

    def test_opposite_angles_have_the_same_barrier(self):
        for theta in (5.0, 20.0):
            plus, minus = self.model(theta), self.model(-theta)
            self.assertEqual(plus.n_f, minus.n_f)
            g = plus.equilibrium_gap(200.0)
            self.assertAlmostEqual(minus.equilibrium_gap(200.0) / g, 1.0, delta=1e-12)
            self.assertAlmostEqual(minus.barrier(200.0, g) / plus.barrier(200.0, g), 1.0,
                                   delta=1e-9)

    def test_turned_layer_points_lie_in_the_block(self):
        m = self.model(10.0)
        self.assertEqual(m.n_f, 396)  # the turned lattice's cell centres inside 20 x 20 a_CG
        self.assertEqual(m.n, m.n_f * 10)
        self.assertTrue(np.all((m.layer_x >= 0) & (m.layer_x < 17.1e-6)))
        self.assertTrue(np.all((m.layer_y >= 0) & (m.layer_y < 17.1e-6)))

    def test_incommensurate_angles_cancel_the_corrugation(self):
        # Measured at the aligned sliding gap (1.1137 a_CG): the F_x amplitude of the turned
        # layer is 0.0070 (20 deg) and 0.019 (45 deg) of the aligned one's 5.08e-5 N; at each
        # one's own sliding gap 0.0091 and 0.036 (the barrier 0.0074 and 0.037).
        for theta, bound in ((20.0, 0.012), (45.0, 0.03)):
            m = self.model(theta)
            amp = 0.5 * np.ptp(m.corrugation(200.0, self.X, self.g0)[1])
            self.assertLess(amp, bound * self.amp0, msg=theta)
            self.assertLess(self.own_amplitude(m), 2 * bound * self.amp0, msg=theta)
        # F_x = -dU/dX of the sum as of each pair (central differences on 4001 phases).
        X = m.phases(4001)
        U, F, _ = m.corrugation(200.0, X, self.g0)
        self.assertLess(np.abs(F + np.gradient(U, X))[2:-2].max(), 2e-3 * np.abs(F).max())

    def test_mismatched_levels_cancel_the_corrugation(self):
        # a_CG(slider)/a_CG(substrate) = 1.2 (N_l = 3600, 17 x 17 x 8 cells) and 0.8456 (Cu at
        # N_l = 2000, 24 x 24 x 12 cells): measured at their own sliding gaps the layer's F_x
        # amplitude is 0.055 and 0.082 of the aligned layer's (0.076 and 0.057 per particle).
        for m, ratio in ((self.model(slider_um=[17.442, 17.442, 8.208], n_l=3600), 1.2),
                         (self.model(slider_um=[17.35152, 17.35152, 8.67576], n_l=2000,
                                     material="Cu"), 2000 * 3.6149 / (3000 * 2.85))):
            self.assertAlmostEqual(m.a_sl / m.a_sub, ratio, delta=1e-12)
            self.assertLess(self.own_amplitude(m), 0.15 * self.amp0, msg=ratio)

    def test_a_turned_slider_slides_smoothly_where_the_aligned_one_sticks(self):
        m = self.model(20.0)
        r = sse.reduced_run(m, 200.0, 1.0, 1e6, passages=100)
        self.assertEqual(r["stick_fraction"], 0.0)
        self.assertLess(abs(r["drive_cof"]), 1e-3 * OLD_REDUCED["drive_cof"])
        self.assertLess(m.estimates(200.0)["eta"], 0.2)


class Materials(unittest.TestCase):
    def test_a_copper_slider_from_the_materials_file(self):
        cfg = {"slider": {"material": "Cu", "n_l": 2000},
               "model": {"slider_um": [17.35152, 17.35152, 8.67576]}}
        m = sse.Model(cfg)
        m_cu = 63.546e-3 / sse.AVOGADRO
        self.assertEqual(m.slider.lattice, "fcc")
        self.assertAlmostEqual(m.slider.a / (2000 * 3.6149e-10), 1.0, delta=1e-15)
        self.assertAlmostEqual(m.slider.M / (4 * 2000 ** 3 * m_cu), 1.0, delta=1e-15)
        self.assertAlmostEqual(m.slider.h0 / (1.2 * (m.slider.M / 8960.0) ** (1 / 3)), 1.0,
                               delta=1e-15)
        self.assertEqual(m.slider.cells, [24, 24, 12])
        self.assertEqual(m.n_f, 576)
        # The substrate keeps [material]: the paper's bcc Fe at model.n_l.
        self.assertAlmostEqual(m.substrate.M / (2 * 3000 ** 3 * 55.845e-3 / sse.AVOGADRO), 1.0,
                               delta=1e-15)
        self.assertAlmostEqual(m.h, 0.5 * (m.slider.h0 + m.substrate.h0), delta=1e-20)
        # The same metal as an inline table.
        inline = dict(sse.load_materials()["Cu"])
        same = sse.Model({"slider": {"material": inline, "n_l": 2000},
                          "model": {"slider_um": [17.35152, 17.35152, 8.67576]}})
        self.assertEqual((same.slider.a, same.slider.M, same.slider.h0),
                         (m.slider.a, m.slider.M, m.slider.h0))

    def test_what_does_not_build(self):
        with self.assertRaises(sse.GeometryError):
            sse.Model({"slider": {"material": "Unobtainium"}})
        with self.assertRaises(sse.GeometryError):
            sse.Model({"slider": {"material": {"lattice": "fcc", "a_angstrom": 3.6}}})
        with self.assertRaisesRegex(sse.GeometryError, "not a whole number.*3750, 3000, 2500"):
            sse.Model({"slider": {"n_l": 3600}})
        # The command line says so with exit status 2.
        p = subprocess.run([sys.executable, SCRIPT, "--lubricity", "0", "--slider-n-l", "3600"],
                           capture_output=True, text=True)
        self.assertEqual(p.returncode, 2)
        self.assertIn("not a whole number", p.stderr)


if __name__ == "__main__":
    unittest.main()
