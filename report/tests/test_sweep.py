"""The report of a series of shear tests under normal load (sweep.json), on a synthetic sweep with
a known Coulomb line: tau = 0 + 0.4 sigma (peak), 0.32 sigma (residual), sigma the stress carried
across the shear plane = nominal + 250 Pa (the weight term) + scatter."""

import json
import math
import os
import re
import subprocess
import sys
import unittest
import xml.etree.ElementTree as ElementTree

import numpy as np
from scipy import stats as scipy_stats

from shearbox_report import ensemble, figures_sweep, report, style, sweep

from . import synthetic, synthetic_sweep
from .helpers import TemporaryFolder, png_size

REPORT_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SWEEP_FIGURES = ["tau_sigma", "dilatancy", "stress_three_ways"]


def run_report(results_dir, *extra):
    env = dict(os.environ, PYTHONPATH=REPORT_DIR, MPLBACKEND="Agg")
    return subprocess.run([sys.executable, "-m", "shearbox_report", results_dir, *extra],
                          env=env, capture_output=True, text=True, timeout=300)


def inside(value, interval):
    return interval[0] <= value <= interval[1]


class CoulombFit(unittest.TestCase):
    """The fit itself against numbers worked out independently."""

    def test_exact_line(self):
        sigma = np.array([500.0, 1000.0, 2000.0, 4000.0])
        fit = sweep.coulomb_fit(sigma, 30.0 + 0.5 * sigma)
        self.assertAlmostEqual(fit["c_Pa"], 30.0, places=8)
        self.assertAlmostEqual(fit["tan_phi"], 0.5, places=12)
        self.assertAlmostEqual(fit["phi_deg"], math.degrees(math.atan(0.5)), places=10)
        self.assertAlmostEqual(fit["r2"], 1.0, places=12)
        self.assertAlmostEqual(fit["tan_phi_ci95"][1] - fit["tan_phi_ci95"][0], 0.0, places=10)

    def test_intervals_match_the_textbook(self):
        rng = np.random.default_rng(5)
        sigma = np.repeat([500.0, 1000.0, 2000.0, 4000.0], 3)
        tau = 10.0 + 0.4 * sigma + rng.normal(0, 20.0, len(sigma))
        fit = sweep.coulomb_fit(sigma, tau)
        slope, intercept, _, _, se_slope = scipy_stats.linregress(sigma, tau)
        t = scipy_stats.t.ppf(0.975, len(sigma) - 2)
        self.assertAlmostEqual(fit["tan_phi"], slope, places=12)
        self.assertAlmostEqual(fit["c_Pa"], intercept, places=8)
        self.assertAlmostEqual(fit["tan_phi_ci95"][0], slope - t * se_slope, places=12)
        # se of the intercept from the covariance of numpy's own fit (scaled by RSS / (n - 2))
        _, cov = np.polyfit(sigma, tau, 1, cov=True)
        self.assertAlmostEqual(fit["se_c_Pa"], math.sqrt(cov[1, 1]), places=6)
        self.assertAlmostEqual(fit["c_ci95_Pa"][1], intercept + t * math.sqrt(cov[1, 1]), places=6)

    def test_two_points_have_no_interval_and_one_level_no_fit(self):
        fit = sweep.coulomb_fit([1000.0, 2000.0], [400.0, 800.0])
        self.assertEqual(fit["dof"], 0)
        self.assertIsNone(fit["tan_phi_ci95"])
        self.assertIsNone(sweep.coulomb_fit([1000.0, 1000.0], [400.0, 410.0]))


class SweepReport(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = TemporaryFolder("sweep-")
        cls.sweep_dir = cls.folder.join("friction")
        cls.params, cls.truth = synthetic_sweep.write_sweep(cls.sweep_dir)
        cls.process = run_report(cls.sweep_dir)
        cls.out = os.path.join(cls.sweep_dir, "report")
        with open(os.path.join(cls.out, "coulomb.json")) as handle:
            cls.doc = json.load(handle)
        with open(os.path.join(cls.out, "sweep.html")) as handle:
            cls.page = handle.read()
        with open(os.path.join(cls.sweep_dir, "sweep.json")) as handle:
            cls.spec = json.load(handle)

    @classmethod
    def tearDownClass(cls):
        cls.folder.remove()

    def test_command_succeeds(self):
        self.assertEqual(self.process.returncode, 0, self.process.stderr)
        self.assertIn("peak: c = ", self.process.stdout)
        self.assertIn("sweep.html", self.process.stdout)

    def test_fit_recovers_the_line(self):
        self.assertTrue(self.doc["fit"])
        for kind, tan_phi in (("peak", self.params["tan_phi_peak"]),
                              ("residual", self.params["tan_phi_residual"])):
            with self.subTest(kind=kind):
                fit = self.doc[kind]
                self.assertEqual(fit["n"], len(self.spec["runs"]))
                self.assertTrue(inside(tan_phi, fit["tan_phi_ci95"]), fit)
                self.assertTrue(inside(0.0, fit["c_ci95_Pa"]), fit)
                self.assertAlmostEqual(fit["mu"], fit["tan_phi"])
                self.assertAlmostEqual(fit["phi_deg"], math.degrees(math.atan(fit["tan_phi"])))
                self.assertGreater(fit["r2"], 0.99)

    def test_nominal_stress_gives_a_spurious_cohesion(self):
        for kind, tan_phi in (("peak", self.params["tan_phi_peak"]),
                              ("residual", self.params["tan_phi_residual"])):
            with self.subTest(kind=kind):
                fit = self.doc["against_nominal"][kind]
                self.assertFalse(inside(0.0, fit["c_ci95_Pa"]), fit)
                # The weight term times tan(phi): 250 Pa x tan(phi).
                self.assertTrue(inside(tan_phi * self.params["weight_Pa"], fit["c_ci95_Pa"]), fit)
        self.assertAlmostEqual(self.doc["against_nominal"]["weight_term_Pa"],
                               np.mean([t["sigma_plane_Pa"] for t in self.truth])
                               - np.mean([1e3 * r["normal_stress_kPa"] for r in self.spec["runs"]]),
                               delta=1.0)

    def test_runs_agree_with_their_summaries(self):
        self.assertEqual(len(self.doc["runs"]), len(self.spec["runs"]))
        sigma, peak = [], []
        for entry, row in zip(self.spec["runs"], self.doc["runs"]):
            with self.subTest(run=entry["dir"]):
                with open(os.path.join(self.sweep_dir, entry["dir"], "summary.json")) as handle:
                    summary = json.load(handle)
                results = summary["shear_results"]
                self.assertEqual(row["dir"], entry["dir"])
                self.assertEqual(row["seed"], entry["seed"])
                self.assertEqual(row["normal_stress_nominal_Pa"], 1e3 * entry["normal_stress_kPa"])
                self.assertEqual(row["normal_stress_plane_Pa"], results["normal_stress_plane_Pa"])
                self.assertEqual(row["peak_shear_stress_Pa"], results["peak"]["shear_stress_Pa"])
                self.assertEqual(row["peak_shear_displacement_mm"],
                                 results["peak"]["shear_displacement_mm"])
                self.assertEqual(row["peak_lid_displacement_mm"],
                                 results["peak"]["lid_displacement_mm"])
                self.assertEqual(row["residual_shear_stress_Pa"],
                                 results["residual"]["shear_stress_Pa"])
                self.assertEqual(row["stiffness_number"], summary["lid"]["stiffness_number"])
                self.assertEqual(row["shear_speed_m_per_s"], summary["lid"]["shear_speed_m_per_s"])
                self.assertEqual(row["inertial_number_max"], results["inertial_number_max"])
                self.assertEqual(row["source"], "summary.json shear_results")
                # The package's recomputation from timeseries.csv says the same.
                again = row["from_series"]
                self.assertAlmostEqual(again["peak"]["shear_stress_Pa"],
                                       results["peak"]["shear_stress_Pa"], places=6)
                self.assertAlmostEqual(again["normal_stress_plane_Pa"],
                                       results["normal_stress_plane_Pa"], places=6)
                self.assertAlmostEqual(again["residual"]["from_mm"],
                                       results["residual"]["from_mm"], places=9)
                sigma.append(results["normal_stress_plane_Pa"])
                peak.append(results["peak"]["shear_stress_Pa"])
        # The fit in coulomb.json is the least-squares line through these very numbers.
        slope, intercept = np.polyfit(sigma, peak, 1)
        self.assertAlmostEqual(self.doc["peak"]["tan_phi"], slope, places=10)
        self.assertAlmostEqual(self.doc["peak"]["c_Pa"], intercept, places=6)

    def test_level_means(self):
        levels = self.doc["levels"]
        self.assertEqual([level["normal_stress_nominal_Pa"] for level in levels],
                         [1e3 * v for v in self.params["levels_kPa"]])
        for level in levels:
            rows = [r for r in self.doc["runs"]
                    if r["normal_stress_nominal_Pa"] == level["normal_stress_nominal_Pa"]]
            self.assertEqual(level["runs"], len(self.params["seeds"]))
            self.assertAlmostEqual(level["peak_shear_stress_Pa"],
                                   np.mean([r["peak_shear_stress_Pa"] for r in rows]))
            self.assertAlmostEqual(level["normal_stress_plane_Pa_std"],
                                   np.std([r["normal_stress_plane_Pa"] for r in rows], ddof=1))

    def test_self_weight_case_from_the_time_series(self):
        sw = self.doc["self_weight"]
        self.assertEqual(sw["source"], "timeseries.csv")
        paper = os.path.join(os.path.dirname(self.sweep_dir), "paper")
        series = synthetic_sweep._read_series(os.path.join(paper, "timeseries.csv"))
        header, rows = series
        shear = [r for r in rows if r[header.index("stage")] == "shear"]
        d = np.array([float(r[header.index("shear_displacement_mm")]) for r in shear])
        sigma = np.array([float(r[header.index("normal_stress_plane_Pa")]) for r in shear])
        self.assertAlmostEqual(sw["normal_stress_plane_Pa"], sigma[d >= 0.75 * d[-1] - 1e-9].mean())
        fit = self.doc["peak"]
        self.assertAlmostEqual(sw["peak_line_at_sigma_Pa"],
                               fit["c_Pa"] + fit["tan_phi"] * sw["normal_stress_plane_Pa"])

    def test_figures(self):
        for name in SWEEP_FIGURES:
            with self.subTest(figure=name):
                width, height = png_size(os.path.join(self.out, "figures", name + ".png"))
                self.assertGreater(min(width, height), 300)
                self.assertLess(max(width, height), 5000)
                root = ElementTree.parse(os.path.join(self.out, "figures", name + ".svg")).getroot()
                self.assertTrue(root.tag.endswith("svg"))

    def test_page_is_self_contained(self):
        self.assertEqual(self.page.count('src="data:image/png;base64,'), len(SWEEP_FIGURES))
        self.assertEqual(re.findall(r'src="(?!data:)', self.page), [])
        self.assertIn("self-weight case", self.page)
        self.assertIn("%.4f" % self.doc["peak"]["tan_phi"], self.page)

    def test_a_lid_run_alone_gets_the_three_ways_figure(self):
        self.assertIn(("stress", figures_sweep.stress_three_ways_sets),
                      [(f[0], f[3]) for f in report.FIGURES])
        run = os.path.join(self.sweep_dir, self.spec["runs"][0]["dir"])
        runset = ensemble.RunSet(run)
        png = style.save(figures_sweep.stress_three_ways_sets([runset]),
                         self.folder.join("single"), "stress")
        self.assertGreater(min(png_size(png)), 300)
        for column, _, _ in sweep.STRESS_WAYS:
            self.assertEqual(sweep.stress_values(runset.first, column)[1], column)


class SingleLevel(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = TemporaryFolder("sweep-one-")
        cls.sweep_dir = cls.folder.join("one")
        synthetic_sweep.write_sweep(cls.sweep_dir, levels_kPa=(1.0,), seeds=(1, 2),
                                    self_weight=False)
        cls.process = run_report(cls.sweep_dir)
        with open(os.path.join(cls.sweep_dir, "report", "coulomb.json")) as handle:
            cls.doc = json.load(handle)

    @classmethod
    def tearDownClass(cls):
        cls.folder.remove()

    def test_no_fit_and_why(self):
        self.assertEqual(self.process.returncode, 0, self.process.stderr)
        self.assertFalse(self.doc["fit"])
        self.assertIsNone(self.doc["peak"])
        self.assertIsNone(self.doc["residual"])
        self.assertIn("1 distinct normal stress level", self.doc["reason"])
        self.assertIn("at least 2", self.doc["reason"])
        self.assertIn("no Coulomb fit", self.process.stdout)
        self.assertEqual(len(self.doc["runs"]), 2)
        with open(os.path.join(self.sweep_dir, "report", "sweep.html")) as handle:
            self.assertIn("no Coulomb fit", handle.read())

    def test_figures_still_drawn(self):
        for name in SWEEP_FIGURES:
            self.assertGreater(min(png_size(os.path.join(self.sweep_dir, "report", "figures",
                                                         name + ".png"))), 300)


class ConstantHeightAndEnsembleSelfWeight(unittest.TestCase):
    """The lid holds its height: sigma rises 30 % over the peak, so the peak is fitted against
    the stress over the peak's bin; the self-weight case is an ensemble of two seeds."""

    @classmethod
    def setUpClass(cls):
        cls.folder = TemporaryFolder("sweep-height-")
        cls.sweep_dir = cls.folder.join("height")
        cls.params, cls.truth = synthetic_sweep.write_sweep(
            cls.sweep_dir, seeds=(1, 2), lid_mode="height", self_weight_seeds=2)
        cls.sw = sweep.Sweep(cls.sweep_dir)
        cls.doc = cls.sw.coulomb()

    @classmethod
    def tearDownClass(cls):
        cls.folder.remove()

    def test_peak_against_the_stress_at_the_peak(self):
        self.assertTrue(self.doc["constant_height"])
        self.assertEqual(self.doc["sigma_key"]["peak"], "normal_stress_plane_at_peak_Pa")
        self.assertEqual(self.doc["sigma_key"]["residual"], "normal_stress_plane_Pa")
        self.assertTrue(inside(self.params["tan_phi_peak"], self.doc["peak"]["tan_phi_ci95"]))
        self.assertTrue(inside(self.params["tan_phi_residual"],
                               self.doc["residual"]["tan_phi_ci95"]))
        for row, truth in zip(self.doc["runs"], self.truth):
            self.assertAlmostEqual(row["normal_stress_plane_at_peak_Pa"] / truth["sigma_at_peak_Pa"],
                                   1.0, delta=0.01)

    def test_self_weight_ensemble(self):
        self.assertEqual(len(self.sw.self_weight_runs), 2)
        sw = self.doc["self_weight"]
        self.assertEqual(sw["seeds"], 2)
        self.assertAlmostEqual(sw["peak_shear_stress_Pa"],
                               np.mean([r["peak_shear_stress_Pa"] for r in self.sw.self_weight_rows]))
        fits, _ = self.sw.fits()
        for name, fig in (("tau_sigma", figures_sweep.tau_sigma(self.sw, fits)),
                          ("three", figures_sweep.stress_three_ways(self.sw))):
            self.assertGreater(min(png_size(style.save(fig, self.folder.join("f"), name))), 300)


class PaperRunWithoutLidColumns(unittest.TestCase):
    """A run written before the lid existed: the wall's and the plane's stresses come from the
    force columns over the width."""

    def test_derived_from_force_columns(self):
        folder = TemporaryFolder("nolid-")
        try:
            synthetic.write_run(folder.path, with_snapshots=False)
            run = ensemble.RunSet(folder.path).first
            wall, source = sweep.stress_values(run, "shear_stress_wall_Pa")
            self.assertEqual(source, "shear_force_N_per_m / width")
            np.testing.assert_allclose(wall, run.shear("shear_force_N_per_m") / 0.030)
            _, source = sweep.stress_values(run, "shear_stress_upper_box_Pa")
            self.assertTrue(source.startswith("-(balance"))
        finally:
            folder.remove()


if __name__ == "__main__":
    unittest.main()
