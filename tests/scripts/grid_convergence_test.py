"""The grid convergence index against solutions whose order is known.

Oracle: a quantity that follows phi(h) = phi0 + C h^p exactly. Three meshes
of it must give back p and phi0 to round-off, for a constant and for a
varying refinement ratio, and the fine mesh's GCI must be the safety factor
times its true error. Tolerances: 1e-12 relative where the formula is closed
(constant ratio), 1e-9 where p comes from a fixed-point iteration.
"""

import math
import pathlib
import sys
import unittest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts" / "studies"))
import grid_convergence  # noqa: E402


def exact(phi0, constant, order, spacings):
    return [phi0 + constant * h**order for h in spacings]


class GridConvergenceTest(unittest.TestCase):
    def test_constant_ratio_gives_back_order_and_limit(self):
        spacings = (0.001, 0.002, 0.004)
        values = exact(0.080, 2.5, 1.5, spacings)  # a depth in m rising towards 80 mm
        study = grid_convergence.grid_convergence(spacings, values)
        self.assertEqual(study.behaviour, "monotonic")
        self.assertAlmostEqual(study.observed_order, 1.5, delta=1e-12)
        self.assertAlmostEqual(study.extrapolated, 0.080, delta=1e-12 * 0.080)
        # On exact data Richardson's estimate is the true error, so the GCI
        # is 1.25 times the fine mesh's true relative error.
        true_error = abs(values[0] - 0.080) / values[0]
        self.assertAlmostEqual(study.gci_fine, 1.25 * true_error, delta=1e-12 * true_error)
        self.assertAlmostEqual(study.error_bar(), 1.25 * abs(values[0] - 0.080), delta=1e-15)
        # Roache's asymptotic check: GCI32 / (r^p GCI21) = phi1 / phi2 here.
        self.assertAlmostEqual(study.asymptotic_ratio, values[0] / values[1], delta=1e-12)

    def test_varying_ratio_is_solved_by_iteration(self):
        spacings = (0.001, 0.0015, 0.003)  # r21 = 1.5, r32 = 2
        values = exact(0.078, -4.0, 1.7, spacings)  # falling towards the limit
        study = grid_convergence.grid_convergence(spacings, values)
        self.assertEqual(study.behaviour, "monotonic")
        self.assertAlmostEqual(study.observed_order, 1.7, delta=1e-9)
        self.assertAlmostEqual(study.extrapolated, 0.078, delta=1e-9 * 0.078)

    def test_a_wrong_ratio_gives_a_wrong_order(self):
        # The order comes from the spacings: given 1, 2, 4 for data made on
        # 1, 3, 9, the order read is ln 3^p / ln 2, not p. A check that
        # ignored the spacings would pass this with p = 1.
        values = exact(0.05, 1.0, 1.0, (0.001, 0.003, 0.009))
        study = grid_convergence.grid_convergence((0.001, 0.002, 0.004), values)
        self.assertAlmostEqual(study.observed_order, math.log(3) / math.log(2), delta=1e-12)

    def test_oscillation_gives_the_spread_and_no_extrapolation(self):
        study = grid_convergence.grid_convergence((1, 2, 4), (1.0, 1.1, 0.95))
        self.assertEqual(study.behaviour, "oscillatory")
        self.assertTrue(math.isnan(study.observed_order))
        self.assertTrue(math.isnan(study.extrapolated))
        self.assertAlmostEqual(study.gci_fine, (1.1 - 0.95) / 2, delta=1e-15)

    def test_differences_that_grow_give_no_error_bar(self):
        # Same sign, but the fine pair differs more than the coarse pair: the
        # meshes move apart as they refine (a negative order).
        study = grid_convergence.grid_convergence((1, 2, 4), (1.3, 1.1, 1.0))
        self.assertEqual(study.behaviour, "divergent")
        self.assertTrue(math.isnan(study.observed_order))
        self.assertTrue(math.isnan(study.error_bar()))

    def test_identical_values_are_converged(self):
        study = grid_convergence.grid_convergence((1, 2, 4), (0.5, 0.5, 0.5))
        self.assertEqual(study.behaviour, "converged")
        self.assertEqual(study.gci_fine, 0.0)

    def test_bad_input_is_refused_with_its_reason(self):
        with self.assertRaisesRegex(ValueError, "exactly three meshes"):
            grid_convergence.grid_convergence((1, 2), (1.0, 1.1))
        with self.assertRaisesRegex(ValueError, "fine to coarse"):
            grid_convergence.grid_convergence((2, 1, 4), (1.0, 1.1, 1.2))
        with self.assertRaisesRegex(ValueError, "value is 0"):
            grid_convergence.grid_convergence((1, 2, 4), (0.0, 1.1, 1.2))


if __name__ == "__main__":
    unittest.main()
