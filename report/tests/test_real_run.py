"""The report of a real run of the C++ program, when one is given: set SHEARBOX_REPORT_RUN to a
results folder (e.g. a reduced run's results/<config>/). Skipped otherwise, so the suite runs
before the simulation can write results."""

import json
import os
import unittest

from shearbox_report import claims, report, results

from .helpers import TemporaryFolder, png_size

RUN = os.environ.get("SHEARBOX_REPORT_RUN", "")


@unittest.skipUnless(RUN and os.path.isdir(RUN), "SHEARBOX_REPORT_RUN names no results folder")
class ReportOfARealRun(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = TemporaryFolder("real-")
        cls.out, cls.claims, cls.figures = report.build(RUN, out_dir=cls.folder.path)

    @classmethod
    def tearDownClass(cls):
        cls.folder.remove()

    def test_seven_claims_with_verdicts(self):
        with open(os.path.join(self.out, "claims.json")) as handle:
            written = json.load(handle)
        self.assertEqual([c["id"] for c in written], list(range(1, 8)))
        # The verdicts written are those of the claims evaluated afresh on the run itself.
        fresh = claims.evaluate(results.Run(RUN))
        self.assertEqual([c["holds"] for c in written], [c["holds"] for c in fresh])

    def test_every_figure_drawn(self):
        for name, _, _, png, error in self.figures:
            with self.subTest(figure=name):
                self.assertIsNone(error)
                self.assertGreater(min(png_size(png)), 300)


if __name__ == "__main__":
    unittest.main()
