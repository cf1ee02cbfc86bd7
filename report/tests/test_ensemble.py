"""An ensemble folder (seed_1 ... seed_N) with a converged-step run beside it."""

import json
import os
import unittest

from shearbox_report import report

from . import synthetic
from .helpers import TemporaryFolder, png_size

FAST = dict(snapshot_step_mm=0.5)


class EnsembleWithComparison(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = TemporaryFolder("ensemble-")
        ensemble = cls.folder.join("paper")
        for seed in (1, 2):
            synthetic.write_run(os.path.join(ensemble, "seed_%d" % seed), seed=seed, **FAST)
        # The third seed has no rise in crossings after its failure: claim 7 holds in 2 of 3.
        synthetic.write_run(os.path.join(ensemble, "seed_3"), seed=3, **FAST,
                            **synthetic.DOCTORED[7])
        converged = cls.folder.join("paper_converged")
        synthetic.write_run(converged, seed=7, dt_s=2.5e-5, **FAST)
        cls.out, cls.claims, cls.figures = report.build(ensemble, [converged])
        with open(os.path.join(cls.out, "report.html")) as handle:
            cls.page = handle.read()

    @classmethod
    def tearDownClass(cls):
        cls.folder.remove()

    def test_written_into_results_report(self):
        self.assertEqual(self.out, os.path.join(self.folder.join("paper"), "report"))
        with open(os.path.join(self.out, "claims.json")) as handle:
            self.assertEqual(len(json.load(handle)), 7)

    def test_claims_counted_over_seeds(self):
        for c in self.claims:
            with self.subTest(claim=c["id"]):
                self.assertEqual(c["seeds"], 3)
                self.assertEqual(len(c["measured"]["per_seed"]), 3)
                expected = 2 if c["id"] == 7 else 3
                self.assertEqual(c["holds_in_seeds"], expected)
                self.assertTrue(c["holds"])
        self.assertEqual(self.claims[6]["holds_per_seed"], [True, True, False])
        signs = self.claims[4]["measured"]["slope_signs"]
        self.assertEqual(signs["contacts_upper"], {"right_sign": 3, "seeds": 3})
        self.assertIn("holds in 2 of 3 seeds", self.page)

    def test_comparison_beside(self):
        label = "paper_converged, dt = 2.5e-05 s"
        for c in self.claims:
            self.assertIn(label, c["compare"])
            self.assertTrue(c["compare"][label]["holds"])
        self.assertIn(label, self.page)

    def test_every_figure_drawn(self):
        for name, _, _, png, error in self.figures:
            with self.subTest(figure=name):
                self.assertIsNone(error)
                width, height = png_size(png)
                self.assertGreater(min(width, height), 300)


if __name__ == "__main__":
    unittest.main()
