"""The series report of a real `shearbox sweep`, when one is given: set SHEARBOX_REPORT_SWEEP to
its results folder (the one holding sweep.json). Skipped otherwise."""

import json
import os
import unittest

from shearbox_report import sweep_report

from .helpers import TemporaryFolder, png_size

SWEEP = os.environ.get("SHEARBOX_REPORT_SWEEP", "")


@unittest.skipUnless(SWEEP and os.path.isfile(os.path.join(SWEEP, "sweep.json")),
                     "SHEARBOX_REPORT_SWEEP names no folder with sweep.json")
class ReportOfARealSweep(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = TemporaryFolder("real-sweep-")
        cls.out, cls.doc, cls.figures = sweep_report.build(SWEEP, out_dir=cls.folder.path)

    @classmethod
    def tearDownClass(cls):
        cls.folder.remove()

    def test_coulomb_json(self):
        with open(os.path.join(self.out, "coulomb.json")) as handle:
            written = json.load(handle)
        self.assertEqual(len(written["runs"]), len(self.doc["runs"]))
        self.assertGreater(len(written["runs"]), 0)
        if written["fit"]:
            for kind in ("peak", "residual"):
                self.assertIsNotNone(written[kind]["tan_phi"])
        else:
            self.assertTrue(written["reason"])

    def test_every_figure_drawn(self):
        for name, _, _, png, error in self.figures:
            with self.subTest(figure=name):
                self.assertIsNone(error)
                self.assertGreater(min(png_size(png)), 300)


if __name__ == "__main__":
    unittest.main()
