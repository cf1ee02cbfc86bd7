"""The bands the figures draw: an ensemble's spread over its seeds, and the Coulomb fit's
confidence band, against their textbook formulas."""

import math
import unittest

import numpy as np
from scipy import stats as scipy_stats

from shearbox_report import ensemble, sweep


class SeriesOnly:
    def __init__(self, d, values):
        self.columns = {"shear_displacement_mm": np.asarray(d, dtype=float), "v": np.asarray(values, dtype=float)}

    def shear(self, column):
        return self.columns[column]


class EnsembleBand(unittest.TestCase):
    def test_mean_and_sample_deviation_on_the_first_seeds_grid(self):
        d = np.linspace(0.0, 4.0, 41)
        runs = [SeriesOnly(d, 2.0 * d), SeriesOnly(d + 0.05, 2.0 * d + 1.0), SeriesOnly(d, 2.0 * d + 3.0)]
        grid, mean, low, high = ensemble.band(runs, lambda run: run.shear("v"))
        self.assertTrue(np.array_equal(grid, d))
        curves = np.vstack([np.interp(d, run.shear("shear_displacement_mm"), run.shear("v")) for run in runs])
        np.testing.assert_allclose(mean, curves.mean(axis=0), rtol=1e-12)
        spread = curves.std(axis=0, ddof=1)  # ensemble.csv's _std: divisor N - 1
        np.testing.assert_allclose(high - mean, spread, rtol=1e-12)
        np.testing.assert_allclose(mean - low, spread, rtol=1e-12)
        self.assertTrue(np.all(spread[1:-1] > 1.0))  # the seeds differ: a band that is not flat

    def test_one_run_has_no_band(self):
        d = np.linspace(0.0, 1.0, 5)
        _, mean, low, high = ensemble.band([SeriesOnly(d, d)], lambda run: run.shear("v"))
        np.testing.assert_allclose(mean, d)
        self.assertIsNone(low)
        self.assertIsNone(high)


class CoulombBand(unittest.TestCase):
    def test_half_width_is_the_confidence_band_of_the_mean_line(self):
        sigma = np.array([500.0, 1000.0, 2000.0, 4000.0, 1000.0, 2000.0])
        tau = np.array([320.0, 600.0, 1150.0, 2300.0, 640.0, 1100.0])
        fit = sweep.coulomb_fit(sigma, tau)
        at = np.array([0.0, 1500.0, 5000.0])
        line, low, high = sweep.line_band(fit, at)
        n, mean = len(sigma), sigma.mean()
        reference = scipy_stats.linregress(sigma, tau)
        residuals = tau - (reference.intercept + reference.slope * sigma)
        s = math.sqrt(np.sum(residuals ** 2) / (n - 2))
        t = scipy_stats.t.ppf(0.975, n - 2)
        half = t * s * np.sqrt(1.0 / n + (at - mean) ** 2 / np.sum((sigma - mean) ** 2))
        np.testing.assert_allclose(line, reference.intercept + reference.slope * at, rtol=1e-12)
        np.testing.assert_allclose(high - line, half, rtol=1e-10)
        np.testing.assert_allclose(line - low, half, rtol=1e-10)
        self.assertGreater(half[2], half[1])  # widest away from the mean stress


if __name__ == "__main__":
    unittest.main()
