"""The report of a series (`shearbox sweep`): coulomb.json, figures/ and one self-contained
sweep.html (figures embedded as base64 PNG, like report.html)."""

import datetime
import json
import os

from . import figures_sweep, style, sweep
from .html import esc, figure_block, number, table, write_page
from .report import plain
from .results import InputError

FIGURES = [
    ("tau_sigma", "Coulomb line: shear stress against normal stress",
     "Peak (filled) and residual (open) shear stress of every run against the normal stress "
     "carried across the shear plane (left) with the least-squares lines and their 95 % "
     "confidence bands, the self-weight case as a star; right, the same runs against the lid's "
     "nominal stress, which the bed's weight and the upper walls' friction distort.",
     lambda sw, fits: figures_sweep.tau_sigma(sw, fits)),
    ("dilatancy", "Shear stress and dilatancy",
     "Shear stress across the plane (top) and the lid's vertical displacement since the start "
     "of shear, up positive (bottom), against the shear displacement: one curve per normal "
     "stress level, the mean over its seeds with a band of +/- one standard deviation.",
     lambda sw, fits: figures_sweep.dilatancy(sw)),
    ("stress_three_ways", "Shear stress three ways",
     "Per stress level and for the self-weight case: the paper's wall force (normal force on "
     "the upper box's right wall), the total horizontal force of the grains on the upper box and "
     "the force carried across the shear plane by the contacts that cross it, each over the "
     "box width, with the Love-Weber sigma_xy of the upper window.",
     lambda sw, fits: figures_sweep.stress_three_ways(sw)),
]


def draw_figures(sw, fits, folder):
    return style.draw_each(FIGURES, lambda function: function(sw, fits), folder)


def _ci(pair, fmt="%.4g"):
    return "n/a" if pair is None else "[%s, %s]" % (fmt % pair[0], fmt % pair[1])


def fit_rows(fit, name):
    if fit is None:
        return [(esc(name), "no fit", "", "", "", "", "")]
    return [(esc(name), esc("%.4g" % fit["c_Pa"]), esc(_ci(fit["c_ci95_Pa"])),
             esc("%.4f" % fit["tan_phi"]), esc(_ci(fit["tan_phi_ci95"], "%.4f")),
             esc("%.2f %s" % (fit["phi_deg"], _ci(fit["phi_ci95_deg"], "%.2f"))),
             esc("%.4f (n = %d)" % (fit["r2"], fit["n"])))]


FIT_HEADER = ["line", "c (Pa)", "c 95 % CI (Pa)", "mu = tan(phi)", "tan(phi) 95 % CI",
              "phi (deg) and CI", "R^2"]


def fit_section(doc):
    parts = ["<h2>The Coulomb line and the internal friction coefficient</h2>"]
    if not doc["fit"]:
        parts.append('<p class="warning">%s.</p>' % esc(doc["reason"]))
        return "\n".join(parts)
    parts.append(
        "<p>tau = c + sigma tan(phi), least squares over all runs (not the level means), sigma "
        "the normal stress carried across the shear plane by the contacts that cross it (mean "
        "over the residual window), tau the %s. 95 %% confidence intervals from Student's t "
        "with n - 2 degrees of freedom. Dry, cohesionless disks should give a c whose interval "
        "contains 0. The intervals measure these runs' scatter about their line, not the spread "
        "between realisations: with one seed a stress a second seed can fall well outside them "
        "(docs/report.md gives a measured case); give --seeds 2 or more for an interval that "
        "includes it. The peak is the largest mean over a 0.1 mm bin: in a bed that slips in "
        "bursts it is the largest of its stress's fluctuations, not a peak followed by "
        "softening.</p>" % esc(", ".join(doc["stress_measure"])))
    rows = fit_rows(doc["peak"], "peak") + fit_rows(doc["residual"], "residual")
    if doc["sigma_key"]["peak"] == "normal_stress_plane_Pa":
        rows += fit_rows(doc.get("peak_sigma_at_peak"),
                         "check: peak against sigma over the peak's 0.1 mm bin")
    parts.append(table(rows, FIT_HEADER))
    if doc["constant_height"]:
        parts.append("<p>The series holds the lid's height in some runs (its normal stress "
                     "moves with shear): the peak is fitted against the plane-carried stress "
                     "over the peak's 0.1 mm bin, the residual against its mean over the "
                     "residual window.</p>")
    nominal = doc["against_nominal"]
    weight = nominal.get("weight_term_Pa")
    parts.append("<h3>The same fit against the lid's nominal stress</h3><p>The plane carries "
                 "on average %s Pa more than the lid gives: the upper bed's weight, and the "
                 "friction of the upper box's walls, which push the dilating bed down and more "
                 "so at higher stress. Fitted against the nominal stress that excess distorts "
                 "the line: were it the same at every stress it would all go into the intercept, "
                 "tan(phi) x %s Pa + c = %s Pa (peak); growing with the stress, it raises the "
                 "slope as well.</p>" % (esc(number(weight)), esc(number(weight)),
                                         esc(number(nominal.get("expected_c_peak_Pa")))))
    parts.append(table(fit_rows(nominal["peak"], "peak, against nominal")
                       + fit_rows(nominal["residual"], "residual, against nominal"), FIT_HEADER))
    return "\n".join(parts)


def self_weight_section(doc):
    sw = doc.get("self_weight")
    if sw is None:
        missing = doc.get("self_weight_missing")
        return ("<h2>The paper's self-weight case</h2><p class=\"warning\">sweep.json names "
                "<code>%s</code>, which holds no run.</p>" % esc(missing)) if missing else ""
    rows = [(esc(k), esc(number(v))) for k, v in sw.items()]
    return ("<h2>The paper's self-weight case beside the series</h2><p>The run without a lid "
            "(<code>%s</code>): the bed's own weight is its only normal load. Its distance from "
            "the fitted lines says whether the weight-only test belongs to the same Coulomb line."
            "</p>%s" % (esc(sw["dir"]), table(rows, ["quantity", "value"])))


LEVEL_COLUMNS = [
    ("normal_stress_nominal_Pa", "sigma nominal (Pa)"), ("runs", "runs"),
    ("normal_stress_plane_Pa", "sigma plane (Pa)"), ("peak_shear_stress_Pa", "peak tau (Pa)"),
    ("peak_shear_displacement_mm", "at dx (mm)"), ("peak_lid_displacement_mm", "at dy (mm)"),
    ("residual_shear_stress_Pa", "residual tau (Pa)"), ("peak_stress_ratio", "peak tau/sigma"),
    ("residual_stress_ratio", "residual tau/sigma")]

THREE_WAYS_COLUMNS = [
    ("normal_stress_nominal_Pa", "sigma nominal (Pa)"),
    ("residual_shear_stress_wall_Pa", "wall (Pa)"),
    ("residual_shear_stress_upper_box_Pa", "upper box (Pa)"),
    ("residual_shear_stress_Pa", "plane (Pa)"),
    ("residual_stress_xy_Pa", "Love-Weber sigma_xy (Pa)")]

RUN_COLUMNS = [
    ("dir", "run"), ("lid_mode", "lid"), ("normal_stress_nominal_Pa", "sigma nominal (Pa)"),
    ("seed", "seed"),
    ("normal_stress_plane_Pa", "sigma plane (Pa)"),
    ("normal_stress_plane_at_peak_Pa", "sigma plane at peak (Pa)"),
    ("peak_shear_stress_Pa", "peak tau (Pa)"), ("peak_shear_displacement_mm", "peak at dx (mm)"),
    ("peak_lid_displacement_mm", "peak at dy (mm)"),
    ("residual_shear_stress_Pa", "residual tau (Pa)"), ("residual_from_mm", "residual from (mm)"),
    ("residual_to_mm", "to (mm)"), ("stiffness_number", "kn/(sigma L)"),
    ("shear_speed_m_per_s", "shear speed (m/s)"), ("inertial_number_max", "I max"),
    ("source", "from")]


def _level_cell(level, key):
    value = level.get(key)
    spread = level.get(key + "_std")
    return esc(number(value) + ("" if spread is None else " +/- %s" % number(spread)))


def tables_section(doc):
    parts = ["<h2>Per stress level (mean +/- sample s.d. over the seeds)</h2>",
             table([[_level_cell(level, k) for k, _ in LEVEL_COLUMNS] for level in doc["levels"]],
                   [h for _, h in LEVEL_COLUMNS]),
             "<h2>The shear stress three ways (residual window, mean over the seeds)</h2>",
             "<p>The paper's wall force over the width, the total horizontal force of the grains "
             "on the upper box over the width, and the force carried across the shear plane by "
             "the contacts that cross it over the width, with the Love-Weber sigma_xy of the "
             "upper window. The fit uses the plane's.</p>",
             table([[_level_cell(level, k) for k, _ in THREE_WAYS_COLUMNS]
                    for level in doc["levels"]], [h for _, h in THREE_WAYS_COLUMNS]),
             "<h2>Per run (as a direct-shear test report gives them)</h2>",
             "<p>Peak: the largest mean of the stress measure over each 0.1 mm of shear, with the "
             "horizontal (lower box) and vertical (lid) displacements at which it occurs; "
             "residual: its mean over the last quarter of the shear; sigma plane: the mean "
             "normal stress carried across the shear plane over that same window. From "
             "summary.json's shear_results where present, else recomputed from timeseries.csv "
             "by the same rule.</p>",
             table([[esc(number(row[k])) for k, _ in RUN_COLUMNS] for row in doc["runs"]],
                   [h for _, h in RUN_COLUMNS])]
    if doc["missing_runs"]:
        parts.append('<p class="warning">Listed in sweep.json but not found (left out): %s</p>'
                     % esc(", ".join(doc["missing_runs"])))
    return "\n".join(parts)


def write_html(path, sw, doc, figures):
    body = [
        "<h1>shearbox series: %s</h1>" % esc(sw.config),
        "<p>Generated %s from <code>%s</code>: %d runs, normal stress %s kPa, seeds %s.</p>"
        % (esc(datetime.datetime.now().strftime("%Y-%m-%d %H:%M")), esc(sw.path), len(sw.rows),
           esc(number(doc["normal_stress_kPa"])), esc(number(doc["seeds"]))),
        fit_section(doc),
        self_weight_section(doc),
        tables_section(doc),
        "<h2>Figures</h2>",
        "\n".join(figure_block(*f) for f in figures),
    ]
    return write_page(path, "shearbox series: " + sw.config, body)


def build(sweep_dir, out_dir=None):
    """Write coulomb.json, figures/ and sweep.html; returns (out_dir, coulomb document, figures)."""
    sw = sweep.Sweep(sweep_dir)
    if not sw.rows:
        raise InputError(sweep_dir, "sweep.json lists no run folder that exists")
    out_dir = os.path.abspath(out_dir or os.path.join(sw.path, "report"))
    os.makedirs(out_dir, exist_ok=True)
    fits, _ = sw.fits()
    doc = plain(sw.coulomb())
    with open(os.path.join(out_dir, "coulomb.json"), "w") as handle:
        json.dump(doc, handle, indent=2)
    figures = draw_figures(sw, fits, os.path.join(out_dir, "figures"))
    write_html(os.path.join(out_dir, "sweep.html"), sw, doc, figures)
    return out_dir, doc, figures
