"""The whole report of a synthetic run, through the command line: every file is there, every
figure is a sensible PNG, and claims.json says what summary.json and timeseries.csv say."""

import csv
import json
import os
import re
import subprocess
import sys
import unittest
import xml.etree.ElementTree as ElementTree

import numpy as np

from . import synthetic
from .helpers import TemporaryFolder, png_size

FIGURES = ["fig3", "fig4", "fig5", "fig6", "fig7", "fig8", "fig9", "stress", "surface", "loci",
           "energy"]
REPORT_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run_report(results_dir, *extra):
    """python3 -m shearbox_report as a user calls it; returns the completed process."""
    env = dict(os.environ, PYTHONPATH=REPORT_DIR, MPLBACKEND="Agg")
    return subprocess.run([sys.executable, "-m", "shearbox_report", results_dir, *extra],
                          env=env, capture_output=True, text=True, timeout=300)


def read_series(path):
    """timeseries.csv read independently of the package: shear rows only, as float arrays."""
    with open(path, newline="") as handle:
        rows = [row for row in csv.DictReader(handle) if row["stage"] == "shear"]
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0] if k != "stage"}


def read_csv(path):
    """A snapshot CSV's numeric columns (the index's label column left out)."""
    with open(path, newline="") as handle:
        rows = list(csv.DictReader(handle))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0] if k != "label"}


class ReportOfARun(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = TemporaryFolder("report-")
        cls.run_dir = cls.folder.join("paper")
        synthetic.write_run(cls.run_dir)
        cls.out = cls.folder.join("out")
        cls.process = run_report(cls.run_dir, "--out", cls.out)
        with open(os.path.join(cls.out, "claims.json")) as handle:
            cls.claims = {c["id"]: c for c in json.load(handle)}
        with open(os.path.join(cls.run_dir, "summary.json")) as handle:
            cls.summary = json.load(handle)
        cls.series = read_series(os.path.join(cls.run_dir, "timeseries.csv"))

    @classmethod
    def tearDownClass(cls):
        cls.folder.remove()

    def test_command_succeeds(self):
        self.assertEqual(self.process.returncode, 0, self.process.stderr)
        self.assertIn("claim 7: holds", self.process.stdout)

    def test_default_output_folder(self):
        out = self.folder.join("small")
        synthetic.write_run(out, snapshot_step_mm=1.0, dense_failure=False)
        # Only the claims and the report matter here; figures may fail on so few snapshots (exit 1,
        # naming them), nothing else may.
        process = run_report(out)
        self.assertIn(process.returncode, (0, 1), process.stderr)
        if process.returncode == 1:
            self.assertIn("figures not drawn:", process.stderr)
        self.assertIn("report: ", process.stdout)
        self.assertTrue(os.path.isfile(os.path.join(out, "report", "claims.json")))
        self.assertTrue(os.path.isfile(os.path.join(out, "report", "report.html")))

    def test_every_figure_is_a_sensible_png_with_an_svg(self):
        for name in FIGURES:
            with self.subTest(figure=name):
                width, height = png_size(os.path.join(self.out, "figures", name + ".png"))
                self.assertGreater(width, 300)
                self.assertGreater(height, 300)
                self.assertLess(width, 5000)
                self.assertLess(height, 5000)
                root = ElementTree.parse(os.path.join(self.out, "figures", name + ".svg")).getroot()
                self.assertTrue(root.tag.endswith("svg"))

    def test_html_is_self_contained(self):
        with open(os.path.join(self.out, "report.html")) as handle:
            page = handle.read()
        self.assertEqual(page.count('src="data:image/png;base64,'), len(FIGURES))
        self.assertEqual(re.findall(r'src="(?!data:)', page), [])
        for k in range(3, 10):
            self.assertIn("Fig. %d" % k, page)
        self.assertIn("config.toml as run", page)
        self.assertEqual(page.count('class="holds"'), 7)

    def test_claims_json_shape(self):
        self.assertEqual(sorted(self.claims), list(range(1, 8)))
        for c in self.claims.values():
            for key in ("id", "claim", "measured", "threshold", "holds"):
                self.assertIn(key, c)
            self.assertIs(c["holds"], True)

    def test_failure_agrees_with_summary(self):
        f = self.summary["critical_failure"]["shear_displacement_mm"]
        self.assertEqual(self.claims[4]["measured"]["f_mm"], f)
        self.assertEqual(self.claims[7]["measured"]["f_mm"], f)
        self.assertEqual(self.claims[5]["measured"]["window_mm"][1], f)
        self.assertTrue(self.claims[4]["measured"]["f_agrees_with_timeseries"])
        self.assertAlmostEqual(self.claims[4]["measured"]["drop_fraction"],
                               self.summary["critical_failure"]["drop_fraction"], places=9)

    def test_claim4_slopes_agree_with_timeseries(self):
        s, f = self.series, self.claims[4]["measured"]["f_mm"]
        before = s["shear_displacement_mm"] <= f
        for column, key in (("contact_force_sum_upper_N_per_m", "slope_upper_N_per_m_per_mm"),
                            ("contact_force_sum_lower_N_per_m", "slope_lower_N_per_m_per_mm")):
            slope = np.polyfit(s["shear_displacement_mm"][before], s[column][before], 1)[0]
            self.assertAlmostEqual(self.claims[4]["measured"][key], slope, places=9)

    def test_claim5_slopes_agree_with_timeseries(self):
        s, m = self.series, self.claims[5]["measured"]
        lo, hi = m["window_mm"]
        rows = (s["shear_displacement_mm"] >= lo - 1e-9) & (s["shear_displacement_mm"] <= hi + 1e-9)
        self.assertEqual(m["rows"], int(rows.sum()))
        for column, key in (("contacts_upper", "contacts_upper"),
                            ("porosity_upper", "porosity_upper"),
                            ("contact_force_sum_upper_N_per_m", "contact_force_sum_upper")):
            slope = np.polyfit(s["shear_displacement_mm"][rows], s[column][rows], 1)[0]
            self.assertAlmostEqual(m[key]["slope_per_mm"] / slope, 1.0, places=9)

    def test_claim3_and_6_agree_with_timeseries(self):
        s = self.series
        self.assertAlmostEqual(self.claims[3]["measured"]["median_p95_m_per_s"],
                               float(np.median(s["fast_speed_p95_m_per_s"])), places=12)
        r = np.corrcoef(s["shear_force_N_per_m"], s["contact_force_sum_upper_N_per_m"])[0, 1]
        self.assertAlmostEqual(self.claims[6]["measured"]["r"], r, places=9)

    def test_claim7_agrees_with_timeseries(self):
        s, m = self.series, self.claims[7]["measured"]
        d, f = s["shear_displacement_mm"], m["f_mm"]
        net = s["crossed_down"] - s["crossed_up"]
        after = (d > f + 1e-9) & (d <= f + 0.5 + 1e-9)
        self.assertAlmostEqual(m["net_down_per_mm_after"], net[after].sum() / m["span_after_mm"])
        self.assertAlmostEqual(m["span_after_mm"], 0.5, places=6)

    def test_claims_1_and_2_agree_with_snapshots(self):
        snaps = os.path.join(self.run_dir, "snapshots")
        m1 = self.claims[1]["measured"]
        surface = read_csv(os.path.join(snaps, "surface_%04d.csv" % m1["snapshot_0mm"]))
        order = np.argsort(surface["x_m"])
        self.assertAlmostEqual(m1["left_0mm_m"], surface["surface_y_m"][order[:3]].mean(), places=12)
        self.assertEqual(m1["end_displacement_mm"], 4.0)
        # Claim 2's first window from the grain files themselves.
        index = read_csv(os.path.join(snaps, "index.csv"))
        with open(os.path.join(snaps, "index.csv")) as handle:
            labels = [row["label"] for row in csv.DictReader(handle)]
        start = int(index["index"][labels.index("shear_0mm")])
        stop = int(index["index"][np.flatnonzero(np.isclose(index["shear_displacement_mm"], 1.0))[-1]])
        a = read_csv(os.path.join(snaps, "grains_%04d.csv" % start))
        b = read_csv(os.path.join(snaps, "grains_%04d.csv" % stop))
        plane, d, width = (self.summary["box"]["shear_plane_y_m"], self.summary["diameter_m"],
                           self.summary["box"]["width_m"])
        keep = ((a["y_m"] > plane) & (b["y_m"] > plane) & (a["x_m"] >= 2 * d)
                & (a["x_m"] <= width - 2 * d) & (b["x_m"] >= 2 * d) & (b["x_m"] <= width - 2 * d))
        slope = np.polyfit(a["x_m"][keep], (b["y_m"] - a["y_m"])[keep], 1)[0]
        self.assertAlmostEqual(self.claims[2]["measured"]["b_per_window"][0], slope, places=9)


class ReportOfAWrongFolder(unittest.TestCase):
    """A folder the report cannot use is the user's mistake: exit code 2 and one line naming the
    folder, no traceback; a bug inside the report still raises."""

    @classmethod
    def setUpClass(cls):
        cls.folder = TemporaryFolder("report-wrong-")
        cls.run_dir = cls.folder.join("paper")
        synthetic.write_run(cls.run_dir, snapshot_step_mm=1.0, dense_failure=False)

    @classmethod
    def tearDownClass(cls):
        cls.folder.remove()

    def assert_input_error(self, process, folder):
        self.assertEqual(process.returncode, 2, process.stderr)
        self.assertNotIn("Traceback", process.stderr)
        lines = process.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, process.stderr)
        self.assertTrue(lines[0].startswith("shearbox report: %s: " % folder), lines[0])

    def test_empty_folder(self):
        empty = self.folder.join("empty")
        os.makedirs(empty)
        self.assert_input_error(run_report(empty), empty)
        self.assertFalse(os.path.exists(os.path.join(empty, "report")))

    def test_missing_folder(self):
        missing = self.folder.join("nosuch")
        self.assert_input_error(run_report(missing), missing)

    def test_general_scene_run(self):
        scene = self.folder.join("bed")
        os.makedirs(scene)
        for name in ("energy.csv", "walls.csv", "config.toml"):
            with open(os.path.join(scene, name), "w") as handle:
                handle.write("time_s\n0\n" if name.endswith(".csv") else "")
        with open(os.path.join(scene, "summary.json"), "w") as handle:
            json.dump({"config": "settling-bed", "steps": 10}, handle)
        process = run_report(scene)
        self.assert_input_error(process, scene)
        self.assertIn("general scene run", process.stderr)

    def test_missing_compare_folder(self):
        missing = self.folder.join("nosuch-compare")
        out = self.folder.join("out-compare")
        self.assert_input_error(run_report(self.run_dir, "--compare", missing, "--out", out), missing)
        self.assertFalse(os.path.exists(out))

    def test_a_bug_still_raises(self):
        from shearbox_report import __main__ as entry, report

        def broken(*_):
            raise KeyError("a bug")
        saved, report.build = report.build, broken
        try:
            with self.assertRaises(KeyError):
                entry.main([self.run_dir])
        finally:
            report.build = saved


if __name__ == "__main__":
    unittest.main()
