"""The statistics the claim tests rest on."""

import unittest

import numpy as np

from shearbox_report import stats


class SlopeWithAr1Error(unittest.TestCase):
    def test_white_noise_keeps_n(self):
        x = np.arange(200.0)
        y = 0.5 * x + np.random.default_rng(1).normal(0, 1, 200)
        fit = stats.slope_with_ar1_error(x, y)
        self.assertAlmostEqual(fit["slope"], 0.5, delta=0.01)
        self.assertLess(abs(fit["rho"]), 0.2)
        self.assertGreater(fit["n_eff"], 0.65 * 200)

    def test_correlated_residuals_shrink_n(self):
        rng = np.random.default_rng(2)
        noise = np.zeros(400)
        for k in range(1, 400):
            noise[k] = 0.9 * noise[k - 1] + rng.normal()
        x = np.arange(400.0)
        fit = stats.slope_with_ar1_error(x, 0.01 * x + noise)
        rho = fit["rho"]
        self.assertGreater(rho, 0.7)
        self.assertAlmostEqual(fit["n_eff"], 400 * (1 - rho) / (1 + rho), places=9)
        plain = np.sqrt(np.sum(stats.linear_fit(x, 0.01 * x + noise)[2] ** 2) / 398
                        / np.sum((x - x.mean()) ** 2))
        self.assertGreater(fit["se"], 2 * plain)

    def test_too_few_points_is_not_significant(self):
        fit = stats.slope_with_ar1_error([0.0, 1.0], [0.0, 1.0])
        self.assertEqual(fit["t"], 0.0)


class RunsAndDrops(unittest.TestCase):
    def test_runs(self):
        self.assertEqual(stats.runs([0, 1, 1, 0, 1, 0, 0, 1]), [(1, 2), (4, 4), (7, 7)])
        self.assertEqual(stats.runs([0, 0]), [])

    def test_largest_drop_within_window(self):
        d = np.arange(0, 1.0, 0.01)
        u = d.copy()
        u[50:] -= 0.3            # a drop of 0.3 right after 0.49 mm
        peak, drop, trough = stats.largest_drop(d, u, 0.2)
        self.assertAlmostEqual(d[peak], 0.49)
        self.assertAlmostEqual(drop, 0.3 - 0.01, places=9)
        self.assertEqual(trough, 50)

    def test_pearson_of_constant_is_nan(self):
        self.assertTrue(np.isnan(stats.pearson([1, 1, 1, 1], [1, 2, 3, 4])))


if __name__ == "__main__":
    unittest.main()
