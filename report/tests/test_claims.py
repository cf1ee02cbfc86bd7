"""Each claim holds on the synthetic run made to satisfy it, and fails on a run whose data
contradict it (tests/synthetic.py DOCTORED), with the other claims untouched."""

import unittest

import numpy as np

from shearbox_report import claims, results

from . import synthetic
from .helpers import TemporaryFolder

# Claims 1 and 2 read the snapshots; the others only the time series, so their doctored runs
# are written without snapshots to keep the suite fast.
NEEDS_SNAPSHOTS = {1, 2}
LIGHT_SNAPSHOTS = dict(snapshot_step_mm=0.5, dense_failure=False)


class SeriesOnly:
    """A run of the shear stage's upper and lower sums only, with a drop of 60 N/m at f_mm."""

    def __init__(self, d, upper, f_mm):
        upper = upper.copy()
        after = (d > f_mm) & (d <= f_mm + 0.1)
        upper[after] -= 60.0
        self.columns = {"shear_displacement_mm": d, "contact_force_sum_upper_N_per_m": upper,
                        "contact_force_sum_lower_N_per_m": 300.0 - 10.0 * d}
        self.summary = {"critical_failure": {"shear_displacement_mm": f_mm}}
        self.f_mm = f_mm

    def shear(self, column):
        return self.columns[column]

    def has(self, column):
        return column in self.columns

    def failure_mm(self):
        return self.f_mm

    def failure_window_mm(self, default):
        return self.summary.get("failure_window_mm", default)


class SevenClaims(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = TemporaryFolder("claims-")
        synthetic.write_run(cls.folder.join("base"), **LIGHT_SNAPSHOTS)
        cls.base = claims.evaluate(results.Run(cls.folder.join("base")))

    @classmethod
    def tearDownClass(cls):
        cls.folder.remove()

    def doctored(self, claim_id):
        path = self.folder.join("doctored_%d" % claim_id)
        options = dict(LIGHT_SNAPSHOTS) if claim_id in NEEDS_SNAPSHOTS else {"with_snapshots": False}
        synthetic.write_run(path, **options, **synthetic.DOCTORED[claim_id])
        return claims.evaluate(results.Run(path))

    def test_all_seven_hold_on_the_undoctored_run(self):
        self.assertEqual([c["id"] for c in self.base], list(range(1, 8)))
        for c in self.base:
            with self.subTest(claim=c["id"]):
                self.assertTrue(c["holds"], "claim %d: %s %s" % (c["id"], c["note"], c["measured"]))

    def test_each_doctored_series_contradicts_its_claim(self):
        for claim_id in range(1, 8):
            with self.subTest(claim=claim_id):
                verdicts = self.doctored(claim_id)
                self.assertFalse(verdicts[claim_id - 1]["holds"], verdicts[claim_id - 1])
                # Doctoring one claim leaves the time-series claims that do not depend on it
                # standing (claims 1 and 2 cannot be tested without snapshots).
                for other in verdicts:
                    if other["id"] != claim_id and (claim_id in NEEDS_SNAPSHOTS
                                                    or other["id"] not in NEEDS_SNAPSHOTS):
                        self.assertTrue(other["holds"], other)

    def test_claim3_one_wall_only_fails(self):
        path = self.folder.join("one_wall")
        synthetic.write_run(path, with_snapshots=False,
                            bursts=((0.8, 0.05), (1.6, 0.06), (2.37, 0.05)))
        verdict = claims.evaluate(results.Run(path))[2]
        self.assertEqual(verdict["measured"]["near_wall_fraction"], 1.0)
        self.assertFalse(verdict["holds"])

    def test_claim4_lower_sum_rising_fails(self):
        path = self.folder.join("lower_rising")
        synthetic.write_run(path, with_snapshots=False, lower_slope=+1.5)
        self.assertFalse(claims.evaluate(results.Run(path))[3]["holds"])

    def test_claim7_equal_counts_over_windows_apart_by_round_off_fail(self):
        # The paper run of session 27: one net crossing down in each window, the windows' spans
        # 0.4999999999999867 and 0.49999999999919886 mm: rates of 2.0000000000000533 and
        # 2.0000000000032045 a mm, which a bare ">" called a rise.
        d = np.array([1.59, 1.6, 2.09, 2.1, 2.5899999999992])
        down, up = np.array([0, 0, 1, 0, 1]), np.zeros(5)
        measured, _, holds = claims.crossing_test(d, down, up, 1.59 + 0.5)
        self.assertEqual((measured["net_down_before"], measured["net_down_after"]), (1.0, 1.0))
        self.assertNotEqual(measured["span_before_mm"], measured["span_after_mm"])
        self.assertFalse(holds)
        down[-1] = 2  # one grain more after f: a real rise
        self.assertTrue(claims.crossing_test(d, down, up, 1.59 + 0.5)[2])

    def test_claim4_notes_a_run_that_ends_in_a_drop(self):
        d = np.linspace(0.0, 4.0, 401)
        upper = 400.0 + 30.0 * d
        end = claims.ending_drop(d, upper)
        self.assertAlmostEqual(end["drop_at_end_N_per_m"], 0.0)  # rising to the end
        upper[d > 3.9] -= 60.0 * (d[d > 3.9] - 3.9) / 0.1  # a fall of about 57 N/m from 3.90 mm
        end = claims.ending_drop(d, upper)
        self.assertAlmostEqual(end["drop_at_end_from_mm"], 3.9)
        self.assertAlmostEqual(end["drop_at_end_N_per_m"], upper[390] - upper[-1])
        self.assertAlmostEqual(end["drop_at_end_fraction"], end["drop_at_end_N_per_m"] / upper[390])
        self.assertNotIn("ends while", self.base[3]["note"])
        note = claims.claim4(SeriesOnly(d, upper, f_mm=2.0))["note"]
        self.assertIn("ends while the upper sum falls", note)  # 57 N/m against 60 at f
        upper[d > 3.9] = upper[390]  # a level end: no note
        self.assertNotIn("ends while", claims.claim4(SeriesOnly(d, upper, f_mm=2.0))["note"])

    def test_claim4_seeks_the_drop_within_the_runs_own_window(self):
        # A fall of 90 N/m spread over the 0.3 mm after f: the default 0.2 mm window holds 60 of it,
        # a run that sought its failure over 0.4 mm (shear_box.record.failure_window) all of it.
        d = np.linspace(0.0, 4.0, 401)
        upper = np.where(d <= 2.0, 400.0 + 30.0 * d, 460.0 - 300.0 * np.minimum(d - 2.0, 0.3))
        run = SeriesOnly(d, upper, f_mm=2.0)
        run.columns["contact_force_sum_upper_N_per_m"] = upper  # without SeriesOnly's own drop
        default = claims.claim4(run)["measured"]
        self.assertEqual(default["window_mm"], claims.DROP_WINDOW_MM)
        self.assertAlmostEqual(default["drop_N_per_m"], 60.0)
        run.summary["failure_window_mm"] = 0.4
        wide = claims.claim4(run)["measured"]
        self.assertEqual(wide["window_mm"], 0.4)
        self.assertAlmostEqual(wide["drop_N_per_m"], 90.0)
        self.assertAlmostEqual(wide["trough_mm"], 2.3)

    def test_claim4_notes_a_bed_still_ringing_as_the_shear_starts(self):
        d = np.linspace(0.0, 4.0, 401)
        run = SeriesOnly(d, 400.0 + 30.0 * np.minimum(d, 2.0), f_mm=2.0)
        run.columns["kinetic_energy_J_per_m"] = np.where(d <= 0.4, 5e-6, 2e-6)
        verdict = claims.claim4(run)
        self.assertAlmostEqual(verdict["measured"]["kinetic_start_ratio"], 2.5)
        self.assertIn("still rings", verdict["note"])
        run.columns["kinetic_energy_J_per_m"] = np.full(len(d), 2e-6)
        self.assertNotIn("still rings", claims.claim4(run)["note"])

    def test_claim4_notes_a_largest_sum_away_from_f(self):
        d = np.linspace(0.0, 4.0, 401)
        rising = 400.0 + 30.0 * d  # largest at the end, 2 mm after f
        verdict = claims.claim4(SeriesOnly(d, rising, f_mm=2.0))
        self.assertAlmostEqual(verdict["measured"]["upper_max_mm"], 4.0)
        self.assertIn("largest at 4.000 mm", verdict["note"])
        peaked = np.where(d <= 2.0, 400.0 + 30.0 * d, 400.0)  # largest at f
        self.assertNotIn("largest at", claims.claim4(SeriesOnly(d, peaked, f_mm=2.0))["note"])

    def test_claim5_porosity_flat_fails(self):
        path = self.folder.join("porosity_flat")
        synthetic.write_run(path, with_snapshots=False, porosity_slope=0.0)
        verdict = claims.evaluate(results.Run(path))[4]
        self.assertFalse(verdict["measured"]["porosity_upper"]["significant"])
        self.assertFalse(verdict["holds"])

    def test_claim5_upper_sum_flat_in_the_window_fails(self):
        path = self.folder.join("upper_flat")
        synthetic.write_run(path, with_snapshots=False, upper_window_slope=0.0)
        verdicts = claims.evaluate(results.Run(path))
        self.assertFalse(verdicts[4]["measured"]["contact_force_sum_upper"]["significant"])
        self.assertFalse(verdicts[4]["holds"])
        self.assertTrue(verdicts[3]["holds"])  # the failure itself is still there


if __name__ == "__main__":
    unittest.main()
