"""The choices behind Figs 4 and 6: the moment of the failure drawn, and the contacts that
opened and formed across it."""

import csv
import os
import unittest

import numpy as np

from shearbox_report import claims, figures_bed, results, snapshots

from . import synthetic
from .helpers import TemporaryFolder


class FailureFigures(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = TemporaryFolder("figures-bed-")
        synthetic.write_run(cls.folder.join("run"))
        cls.bed = results.Run(cls.folder.join("run"))

    @classmethod
    def tearDownClass(cls):
        cls.folder.remove()

    def test_fig4_draws_the_fastest_snapshot_of_the_drop(self):
        path = self.folder.join("burst")
        synthetic.write_run(path)
        run = results.Run(path)
        f, trough = claims.failure_mm(run), claims.failure_trough_mm(run)
        d = run.snapshots["shear_displacement_mm"]
        in_drop = [int(run.snapshots["index"][k])
                   for k in np.flatnonzero((d > f + claims.EDGE_MM) & (d <= trough + claims.EDGE_MM))]
        self.assertGreater(len(in_drop), 2)
        # Make one snapshot of the drop, not the first, the fastest by far in the upper box: its
        # file rewritten with 5 cm/s more, read by a run that has seen none of it.
        chosen = in_drop[len(in_drop) // 2]
        grains_file = os.path.join(path, "snapshots", "grains_%04d.csv" % chosen)
        with open(grains_file) as handle:
            rows = list(csv.reader(handle))
        column = rows[0].index("vx_m_per_s")
        for row in rows[1:]:
            row[column] = repr(float(row[column]) + 0.05)
        with open(grains_file, "w", newline="") as handle:
            csv.writer(handle).writerows(rows)
        fresh = results.Run(path)
        self.assertEqual(figures_bed.burst_snapshot(fresh), chosen)
        self.assertNotEqual(chosen, snapshots.nearest(fresh, f))

    def test_fig4_centres_on_the_fastest_twentieth_of_the_upper_box(self):
        index = snapshots.nearest(self.bed, 1.0)
        grains = {k: np.array(v, dtype=float) for k, v in self.bed.grains(index).items()}
        g = self.bed.geometry
        upper = np.flatnonzero(grains["y_m"] > g.shear_plane_y_m)
        fast = upper[:max(1, len(upper) // 20)]
        grains["vx_m_per_s"][:] = 0.0
        grains["vy_m_per_s"][:] = 0.0
        grains["vy_m_per_s"][fast] = 1.0
        grains["vy_m_per_s"][grains["y_m"] <= g.shear_plane_y_m] = 5.0  # the lower box: ignored
        x, y = figures_bed.fastest_centroid(self.bed, grains)
        self.assertAlmostEqual(x, float(np.mean(grains["x_m"][fast])) * 1e3)
        self.assertAlmostEqual(y, float(np.mean(grains["y_m"][fast])) * 1e3)

    def test_fig6_keys_name_a_pair_whichever_grain_comes_first(self):
        contacts = {"kind": np.array(["grain", "grain", "wall"], dtype=object),
                    "i": np.array([3, 7, 7]), "j": np.array([7, 3, 1])}
        keys = figures_bed.contact_keys(contacts)
        self.assertEqual(keys[0], keys[1])
        self.assertEqual(keys[2], ("wall", 7, 1))


if __name__ == "__main__":
    unittest.main()


class BoxDrawing(unittest.TestCase):
    """The box as summary.json gives it: its lips' length, and mirrored for a shear towards -x."""

    def segments(self, box, shear_mm):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots()
        summary = {"box": dict(width_m=0.06, height_m=0.12, shear_plane_y_m=0.024, left_x_m=0.0, **box)}
        figures_bed.draw_box(ax, results.Geometry(summary), shear_mm)
        lines = [np.asarray(s).round(9).tolist() for s in ax.collections[0].get_segments()]
        plt.close(fig)
        return lines

    def test_lips_lead_and_trail_the_shear(self):
        plus = self.segments({"lip_length_m": 0.005, "direction": "+x"}, 2.0)
        self.assertIn([[60.0, 24.0], [65.0, 24.0]], plus)            # upper lip, leading at the right
        self.assertIn([[2.0, 24.0], [-3.0, 24.0]], plus)             # lower lip, trailing, moved +2 mm
        self.assertIn([[2.0, 24.0], [2.0, 0.0], [62.0, 0.0], [62.0, 24.0]], plus)
        minus = self.segments({"lip_length_m": 0.005, "direction": "-x"}, 2.0)
        self.assertIn([[0.0, 24.0], [-5.0, 24.0]], minus)            # upper lip, leading at the left
        self.assertIn([[58.0, 24.0], [63.0, 24.0]], minus)           # lower lip, trailing, moved -2 mm
        self.assertIn([[-2.0, 24.0], [-2.0, 0.0], [58.0, 0.0], [58.0, 24.0]], minus)
