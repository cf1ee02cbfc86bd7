"""The whole report of one results folder: claims.json, the figures, report.html."""

import json
import os

import numpy as np

from . import claims, ensemble, figures_bed, figures_series, figures_sweep, html, style

# name, title, caption, function, whether it takes all run sets (else the main set's first run)
FIGURES = [
    ("fig3", "Fig. 3: snapshots of the bed",
     "The bed before consolidation (a) and at 0 mm (b), 2 mm (c) and the end of shear (d); "
     "grains coloured by their horizontal layer at the start of shear, so the bands show the "
     "deformation.", figures_bed.fig3, False),
    ("fig4", "Fig. 4: velocity distribution",
     "Grain velocity vectors, coloured by speed, at the fastest moment of the failure: of the "
     "snapshots in the drop after the critical failure f, the one whose upper-box grains have the "
     "largest 95th-percentile speed (f itself is the peak before the drop, when the bed is still "
     "quiet). The whole bed with the centroid of the upper box's fastest 5 % circled, and a close-up "
     "around it.", figures_bed.fig4, False),
    ("fig5", "Fig. 5: contact force distribution",
     "Contact forces just before the critical failure as lines between the centres of touching "
     "grains, width proportional to |F|.", figures_bed.fig5, False),
    ("fig6", "Fig. 6: contact network",
     "The contact network at the last snapshot at or before f and at the snapshot nearest the "
     "bottom of the drop that follows.", figures_bed.fig6, False),
    ("fig7", "Fig. 7: changes in the sum of contact forces",
     "Sum of |F| over the grain-grain contacts above and below the shear plane (interval means).",
     figures_series.fig7, True),
    ("fig8", "Fig. 8: sum of contact forces and interlocking in the upper box",
     "Upper-box contact-force sum beside its contact count and porosity (window fixed at the "
     "start of shear); shaded the window [f - %g mm, f] of claim 5." % claims.INTERLOCK_WINDOW_MM,
     figures_series.fig8, True),
    ("fig9", "Fig. 9: sum of contact forces in the upper box and shear force",
     "Upper-box sum (left axis) with the shear force on the upper box's leading wall, the "
     "Love-Weber estimate sigma_xx times the upper bed's height and the force carried across "
     "the shear plane (right axis).", figures_series.fig9, True),
    ("stress", "Shear stress three ways",
     "The paper's wall force (normal force on the upper box's leading wall), the total horizontal "
     "force of the grains on the upper box and the force carried across the shear plane by the "
     "contacts that cross it, each over the box width, with the Love-Weber sigma_xy of the upper "
     "window: how they differ is the paper's open question. A run without the *_Pa columns has "
     "them derived from the force columns (named in the title).",
     figures_sweep.stress_three_ways_sets, True),
    ("surface", "Free surface profiles",
     "Free surface at 0, 2 mm and the end of shear: the paper's Figs 3b-d as profiles.",
     figures_bed.surface_profiles, False),
    ("loci", "Displacement loci",
     "Paths of upper-box grains over the shear snapshots, magnified (factor in the title): the "
     "convective, anti-clockwise flow of the upper bed.", figures_bed.displacement_loci, False),
    ("energy", "Energy budget",
     "Where the boxes' work goes in the shear stage: the walls' work, what the dashpots and the "
     "sliders dissipate, the changes of the state energies and the closing error, all counted "
     "from the start of shear.", figures_series.energy_budget, True),
]


def plain(value):
    """JSON-ready: numpy scalars to Python, non-finite floats to null."""
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [plain(v) for v in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value) if np.isfinite(value) else None
    return value


def draw_figures(main, compare_sets, folder):
    """Every figure of FIGURES, of all the run sets or of the main set's first run."""
    return style.draw_each(
        FIGURES, lambda function, all_sets: function([main] + list(compare_sets)) if all_sets else function(main.first),
        folder)


def build(results_dir, compare_dirs=(), out_dir=None):
    """Write claims.json, figures/ and report.html; returns (out_dir, claims list, figures)."""
    main = ensemble.RunSet(results_dir)
    compare_sets = [ensemble.RunSet(d) for d in compare_dirs]
    out_dir = os.path.abspath(out_dir or os.path.join(main.path, "report"))
    os.makedirs(out_dir, exist_ok=True)
    combined = plain(ensemble.combined_claims(main, compare_sets))
    with open(os.path.join(out_dir, "claims.json"), "w") as handle:
        json.dump(combined, handle, indent=2)
    figures = draw_figures(main, compare_sets, os.path.join(out_dir, "figures"))
    html.write(os.path.join(out_dir, "report.html"), main, compare_sets, combined, figures)
    return out_dir, combined, figures
