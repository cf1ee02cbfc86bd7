"""A series of shear tests under normal load (`shearbox sweep`, docs/outputs.md): one row per run
in the manner of a direct-shear test report (ASTM D3080: peak and residual shear stress with the
displacements at which they occur), the mean per stress level over the seeds, and the Coulomb line
tau = c + sigma tan(phi) fitted by least squares, with 95 % confidence intervals.

The fit's sigma is the normal stress carried across the shear plane by the contacts that cross it
(`normal_stress_plane_Pa`): the lid's stress plus the upper bed's weight plus what the upper box's
walls add by friction as the bed dilates against them. Fitted against the lid's nominal stress
instead, that excess, which grows with the stress, distorts the line: it goes into the slope as
well as the intercept. That fit is made too, to show it.
"""

import json
import math
import os

import numpy as np
from scipy import stats as scipy_stats

from . import ensemble, results, stats

STRESS_MEASURE = "shear_stress_plane_Pa"   # the stress the peak and residual are taken of
PEAK_BIN_MM = 0.1                          # the peak is the largest mean over each 0.1 mm
RESIDUAL_FRACTION = 0.25                   # the residual window: the last quarter of the shear
CONFIDENCE = 0.95

# The shear stress three ways (and the Love-Weber stress of the bed): column, label, colour.
STRESS_WAYS = [
    ("shear_stress_wall_Pa", "wall: normal force on the upper box's right wall / width", "#111111"),
    ("shear_stress_upper_box_Pa", "upper box: total horizontal force of the grains / width",
     "#c0392b"),
    ("shear_stress_plane_Pa", "plane: force of the contacts crossing the shear plane / width",
     "#2471a3"),
    ("stress_xy_Pa", "Love-Weber sigma_xy of the upper window", "#d68910"),
]


def is_sweep(path):
    return os.path.isfile(os.path.join(path, "sweep.json"))


# --- one run's shear stresses --------------------------------------------------------------------
def stress_values(run, column):
    """A shear-stress column over the shear stage, with where it came from: (values, source).
    Runs written before the lid existed lack the *_Pa columns; the wall and plane stresses are
    then derived from the force columns over the box width, the upper box's from the balance
    columns (minus the walls' and lips' force on the upper bed). (None, None) if neither."""
    if run.has(column):
        return run.shear(column), column
    width = run.geometry.width_m
    if column == "shear_stress_wall_Pa" and run.has("shear_force_N_per_m"):
        return run.shear("shear_force_N_per_m") / width, "shear_force_N_per_m / width"
    if column == "shear_stress_plane_Pa" and run.has("balance_plane_fx_N_per_m"):
        return run.shear("balance_plane_fx_N_per_m") / width, "balance_plane_fx_N_per_m / width"
    parts = ["balance_left_wall_fx_N_per_m", "balance_right_wall_fx_N_per_m",
             "balance_lips_fx_N_per_m"]
    if column == "shear_stress_upper_box_Pa" and all(run.has(p) for p in parts):
        total = sum(run.shear(p) for p in parts)
        return -total / width, "-(balance left + right + lips fx) / width"
    return None, None


def _last_quarter(d):
    """Rows of the residual window: the last quarter of the shear displacement, counted from
    the start of shear (0 mm) to the last row."""
    if not len(d):
        return np.zeros(0, dtype=bool), float("nan"), float("nan")
    start, end = min(float(d[0]), 0.0), float(d[-1])
    lo = start + (1.0 - RESIDUAL_FRACTION) * (end - start)
    return d >= lo - stats.EDGE_MM, lo, end


def _bins(d):
    """The 0.1 mm bin of each displacement d (mm): (0, 0.1] is bin 1, (0.1, 0.2] bin 2, ...; a d
    a round-off above an edge stays in the bin below it."""
    return np.ceil(np.asarray(d, dtype=float) / PEAK_BIN_MM - 1e-9).astype(int)


def _binned_peak(d, tau, lid_mm):
    """The largest mean of tau over the 0.1 mm bins of shear, (0, 0.1], (0.1, 0.2], ..., with
    the mean horizontal and vertical displacements of that bin's rows."""
    bins = _bins(d)
    best = None
    for b in np.unique(bins):
        rows = bins == b
        value = float(np.mean(tau[rows]))
        if best is None or value > best[0]:
            best = (value, float(np.mean(d[rows])),
                    float(np.mean(lid_mm[rows])) if lid_mm is not None else float("nan"))
    return best if best is not None else (float("nan"),) * 3


def sigma_at_peak(run, peak_mm):
    """Mean normal stress carried across the plane over the rows of the 0.1 mm bin that holds
    the peak (the stress the peak was reached under; it moves in a constant-height test)."""
    if peak_mm is None or not run.has("normal_stress_plane_Pa"):
        return None
    d = run.shear("shear_displacement_mm")
    rows = _bins(d) == int(_bins([peak_mm])[0])
    if not rows.any():
        return None
    return float(np.mean(run.shear("normal_stress_plane_Pa")[rows]))


def results_from_series(run, measure=STRESS_MEASURE):
    """shear_results recomputed from timeseries.csv by the rule of docs/outputs.md (used when
    summary.json has none, and shown beside it as a check)."""
    d = run.shear("shear_displacement_mm")
    tau, _ = stress_values(run, measure)
    lid_mm = run.shear("lid_displacement_m") * 1e3 if run.has("lid_displacement_m") else None
    out = {"stress_measure": measure}
    if tau is None or not len(d):
        return out
    peak, at_mm, lid_at = _binned_peak(d, tau, lid_mm)
    window, lo, hi = _last_quarter(d)
    out["peak"] = {"shear_stress_Pa": peak, "shear_displacement_mm": at_mm,
                   "lid_displacement_mm": lid_at}
    out["residual"] = {"shear_stress_Pa": float(np.mean(tau[window])), "from_mm": lo, "to_mm": hi}
    for column in ("shear_stress_wall_Pa", "shear_stress_upper_box_Pa", "stress_xy_Pa",
                   "lid_stress_Pa"):
        values, _ = stress_values(run, column) if column != "lid_stress_Pa" else (
            run.shear(column) if run.has(column) else None, column)
        if values is not None:
            out["residual"][column] = float(np.mean(values[window]))
    if run.has("normal_stress_plane_Pa"):
        out["normal_stress_plane_Pa"] = float(np.mean(run.shear("normal_stress_plane_Pa")[window]))
    if run.has("inertial_number"):
        out["inertial_number_max"] = float(np.nanmax(run.shear("inertial_number")))
    return out


def _get(mapping, *keys):
    node = mapping
    for key in keys:
        if not isinstance(node, dict) or key not in node:
            return None
        node = node[key]
    if isinstance(node, bool) or not isinstance(node, (int, float)):
        return None
    return float(node)


# A row's shear results: its key, and the path to it in summary.json's shear_results (and in
# results_from_series(), which has the same shape).
SHEAR_RESULT_KEYS = (
    ("normal_stress_plane_Pa", ("normal_stress_plane_Pa",)),
    ("peak_shear_stress_Pa", ("peak", "shear_stress_Pa")),
    ("peak_shear_displacement_mm", ("peak", "shear_displacement_mm")),
    ("peak_lid_displacement_mm", ("peak", "lid_displacement_mm")),
    ("residual_shear_stress_Pa", ("residual", "shear_stress_Pa")),
    ("residual_from_mm", ("residual", "from_mm")),
    ("residual_to_mm", ("residual", "to_mm")),
    ("residual_shear_stress_wall_Pa", ("residual", "shear_stress_wall_Pa")),
    ("residual_shear_stress_upper_box_Pa", ("residual", "shear_stress_upper_box_Pa")),
    ("residual_stress_xy_Pa", ("residual", "stress_xy_Pa")),
    ("residual_lid_stress_Pa", ("residual", "lid_stress_Pa")),
    ("inertial_number_max", ("inertial_number_max",)),
)


def run_row(run, nominal_Pa=None, seed=None, folder=None):
    """One row of the table: summary.json's shear_results where it has them, the time series
    otherwise (`source` says which; `from_series` holds the recomputation either way)."""
    s = run.summary
    given = s.get("shear_results") if isinstance(s.get("shear_results"), dict) else None
    measure = (given or {}).get("stress_measure") or STRESS_MEASURE
    series = results_from_series(run, measure)
    use = given if given else series
    lid = s.get("lid") if isinstance(s.get("lid"), dict) else {}
    row = {
        "dir": folder, "seed": seed,
        "normal_stress_nominal_Pa": nominal_Pa if nominal_Pa is not None
        else _get(lid, "target_stress_Pa"),
        "lid_target_stress_Pa": _get(lid, "target_stress_Pa"),
        "lid_mode": lid.get("mode"),
        "stress_measure": measure,
        "stiffness_number": _get(lid, "stiffness_number"),
        "shear_speed_m_per_s": _get(lid, "shear_speed_m_per_s"),
        "dt_s": _get(lid, "dt_s") if _get(lid, "dt_s") is not None else run.dt_s(),
        "source": "summary.json shear_results" if given else "timeseries.csv",
    }
    # The shear results, from the summary's where it has them; a value it lacks is taken from the
    # time series rather than left empty.
    for key, path in SHEAR_RESULT_KEYS:
        value = _get(use, *path)
        row[key] = value if value is not None else _get(series, *path)
    row["normal_stress_plane_at_peak_Pa"] = sigma_at_peak(run, row["peak_shear_displacement_mm"])
    sigma = row["normal_stress_plane_Pa"]
    for kind in ("peak", "residual"):
        tau = row["%s_shear_stress_Pa" % kind]
        row["%s_stress_ratio" % kind] = (tau / sigma if tau is not None and sigma else None)
    row["from_series"] = {k: v for k, v in series.items() if k != "stress_measure"}
    return row


def mean_row(rows, folder):
    """Several rows (the seeds of one case) as one: numbers averaged, the rest from the first."""
    out = {}
    for key, value in rows[0].items():
        values = [r[key] for r in rows]
        if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
            out[key] = float(np.mean(values))
        else:
            out[key] = value
    out["dir"] = folder
    out["seeds"] = len(rows)
    return out


# --- the fit -------------------------------------------------------------------------------------
def coulomb_fit(sigma, tau, confidence=CONFIDENCE):
    """Least squares tau = c + sigma tan(phi) with Student-t confidence intervals.

    With n points and n - 2 degrees of freedom: s^2 = RSS / (n - 2), se(tan phi) = s / sqrt(Sxx),
    se(c) = s sqrt(1/n + mean(sigma)^2 / Sxx), the interval estimate +/- t_{(1+confidence)/2,
    n-2} se. phi's interval is the arctangent of tan(phi)'s. With n = 2 the line is exact and the
    intervals are undefined (null). Returns None with fewer than two distinct sigma."""
    x = np.asarray(sigma, dtype=float)
    y = np.asarray(tau, dtype=float)
    ok = np.isfinite(x) & np.isfinite(y)
    x, y = x[ok], y[ok]
    n = len(x)
    if n < 2 or np.ptp(x) == 0:
        return None
    c, slope, residuals = stats.linear_fit(x, y)
    c, slope = float(c), float(slope)
    xm, ym = x.mean(), y.mean()
    sxx = float(np.sum((x - xm) ** 2))
    rss = float(np.sum(residuals ** 2))
    tss = float(np.sum((y - ym) ** 2))
    dof = n - 2
    out = {"c_Pa": c, "tan_phi": slope, "mu": slope, "phi_deg": math.degrees(math.atan(slope)),
           "r2": 1.0 - rss / tss if tss > 0 else 1.0, "n": n, "dof": dof,
           "sigma_mean_Pa": float(xm), "sxx_Pa2": sxx, "confidence": confidence,
           "c_ci95_Pa": None, "tan_phi_ci95": None, "phi_ci95_deg": None,
           "se_c_Pa": None, "se_tan_phi": None, "t": None, "s_Pa": None}
    if dof > 0:
        s = math.sqrt(rss / dof)
        t = float(scipy_stats.t.ppf(0.5 + confidence / 2.0, dof))
        se_slope = s / math.sqrt(sxx)
        se_c = s * math.sqrt(1.0 / n + xm * xm / sxx)
        out.update(s_Pa=s, t=t, se_tan_phi=se_slope, se_c_Pa=se_c,
                   tan_phi_ci95=[slope - t * se_slope, slope + t * se_slope],
                   c_ci95_Pa=[c - t * se_c, c + t * se_c])
        out["phi_ci95_deg"] = [math.degrees(math.atan(v)) for v in out["tan_phi_ci95"]]
    return out


def line_band(fit, sigma):
    """The fitted line at sigma and its confidence band for the mean (None without a CI)."""
    sigma = np.asarray(sigma, dtype=float)
    line = fit["c_Pa"] + fit["tan_phi"] * sigma
    if fit["s_Pa"] is None:
        return line, None, None
    half = fit["t"] * fit["s_Pa"] * np.sqrt(1.0 / fit["n"]
                                            + (sigma - fit["sigma_mean_Pa"]) ** 2 / fit["sxx_Pa2"])
    return line, line - half, line + half


# --- the series ----------------------------------------------------------------------------------
class Level:
    """The runs of one nominal stress level (its seeds)."""

    def __init__(self, nominal_Pa, runs, rows):
        self.nominal_Pa = nominal_Pa
        self.runs = runs
        self.rows = rows

    def label(self):
        return "%g kPa" % (self.nominal_Pa / 1e3)


class Sweep:
    """sweep.json, the runs it lists (those that exist), and the self-weight run if named."""

    def __init__(self, path):
        self.path = os.path.abspath(path)
        with open(os.path.join(self.path, "sweep.json")) as handle:
            try:
                self.spec = json.load(handle)
            except ValueError as error:
                raise results.InputError(path, "sweep.json is not valid JSON (%s)" % error) from None
        if not isinstance(self.spec, dict):
            raise results.InputError(path, "sweep.json is not a JSON object")
        self.name = os.path.basename(self.path.rstrip(os.sep))
        self.config = self.spec.get("config", self.name)
        self.runs, self.rows, self.missing = [], [], []
        for entry in self.spec.get("runs", []):
            folder = os.path.normpath(os.path.join(self.path, entry["dir"]))
            if not results.is_run(folder):
                self.missing.append(entry["dir"])
                continue
            run = results.Run(folder)
            nominal = entry.get("normal_stress_kPa")
            self.runs.append(run)
            self.rows.append(run_row(run, None if nominal is None else 1e3 * float(nominal),
                                     entry.get("seed"), entry["dir"]))
        self.levels = []
        for nominal in sorted({r["normal_stress_nominal_Pa"] for r in self.rows
                               if r["normal_stress_nominal_Pa"] is not None}):
            keep = [k for k, r in enumerate(self.rows) if r["normal_stress_nominal_Pa"] == nominal]
            self.levels.append(Level(nominal, [self.runs[k] for k in keep],
                                     [self.rows[k] for k in keep]))
        # The self-weight case: one run, or the seed_N runs of an ensemble (their mean).
        self.self_weight_runs, self.self_weight_rows = [], []
        self.self_weight_row = None
        self.self_weight_dir = self.spec.get("self_weight")
        if self.self_weight_dir:
            folder = os.path.normpath(os.path.join(self.path, self.self_weight_dir))
            seeds = ensemble.seed_folders(folder) if os.path.isdir(folder) else []
            folders = seeds or ([folder] if results.is_run(folder) else [])
            for k, path in enumerate(folders):
                run = results.Run(path)
                name = (os.path.join(self.self_weight_dir, os.path.basename(path)) if seeds
                        else self.self_weight_dir)
                self.self_weight_runs.append(run)
                self.self_weight_rows.append(run_row(run, 0.0, k + 1 if seeds else None, name))
            if self.self_weight_rows:
                self.self_weight_row = mean_row(self.self_weight_rows, self.self_weight_dir)

    @property
    def constant_height(self):
        """True when some run holds the lid's height (its normal stress moves during shear)."""
        return any(r["lid_mode"] not in (None, "stress") for r in self.rows)

    def sigma_key(self, kind):
        """The normal stress a peak or residual is fitted against: the plane-carried stress over
        the residual window (docs/outputs.md); for the peak of a constant-height series, the
        plane-carried stress over the peak's 0.1 mm bin, since there sigma moves with shear."""
        if kind == "peak" and self.constant_height:
            return "normal_stress_plane_at_peak_Pa"
        return "normal_stress_plane_Pa"

    def sigma_of(self, row, kind):
        return row.get(self.sigma_key(kind))

    def level_means(self):
        """Per nominal stress level: mean and standard deviation over its seeds."""
        keys = ["normal_stress_plane_Pa", "normal_stress_plane_at_peak_Pa", "peak_shear_stress_Pa", "peak_shear_displacement_mm",
                "peak_lid_displacement_mm", "residual_shear_stress_Pa", "peak_stress_ratio",
                "residual_stress_ratio", "inertial_number_max", "residual_shear_stress_wall_Pa",
                "residual_shear_stress_upper_box_Pa", "residual_stress_xy_Pa"]
        out = []
        for level in self.levels:
            entry = {"normal_stress_nominal_Pa": level.nominal_Pa, "runs": len(level.rows),
                     "seeds": [r["seed"] for r in level.rows]}
            for key in keys:
                values = np.array([r[key] for r in level.rows if r[key] is not None], dtype=float)
                entry[key] = float(np.mean(values)) if len(values) else None
                entry[key + "_std"] = float(np.std(values, ddof=1)) if len(values) > 1 else None
            out.append(entry)
        return out

    def fits(self):
        """The Coulomb lines, peak and residual, against the plane-carried and against the
        nominal normal stress; (fits, reason) with reason a sentence when there is no fit."""
        levels = sorted({r["normal_stress_nominal_Pa"] for r in self.rows
                         if r["normal_stress_nominal_Pa"] is not None})
        if len(levels) < 2:
            return None, ("no Coulomb fit: the series has %d distinct normal stress level%s "
                          "(%s); a line through sigma = 0 would be an assumption, not a fit, so "
                          "at least 2 levels are needed"
                          % (len(levels), "" if len(levels) == 1 else "s",
                             ", ".join("%g kPa" % (v / 1e3) for v in levels) or "none"))
        out = {}
        for against in ("plane", "nominal", "plane_at_peak"):
            for kind in ("peak", "residual"):
                if against == "plane_at_peak" and kind == "residual":
                    continue
                key = {"plane": self.sigma_key(kind), "nominal": "normal_stress_nominal_Pa",
                       "plane_at_peak": "normal_stress_plane_at_peak_Pa"}[against]
                sigma = [r.get(key) if r.get(key) is not None else np.nan for r in self.rows]
                tau = [r["%s_shear_stress_Pa" % kind] if r["%s_shear_stress_Pa" % kind] is not None
                       else np.nan for r in self.rows]
                fit = coulomb_fit(sigma, tau)
                if fit is not None:
                    fit["levels"] = len(levels)
                out[(against, kind)] = fit
        if out[("plane", "peak")] is None:
            return out, ("no Coulomb fit against the plane-carried stress: the runs have no "
                         "normal_stress_plane_Pa that differs between them")
        return out, None

    def self_weight_summary(self, fits):
        """The self-weight case beside the series: its numbers and the fitted lines' value at its
        sigma (how far the weight-only test sits from the loaded ones' line)."""
        row = self.self_weight_row
        if row is None:
            return None
        out = {k: row.get(k) for k in ("dir", "seeds", "normal_stress_plane_Pa",
                                       "normal_stress_plane_at_peak_Pa", "peak_shear_stress_Pa",
                                   "peak_shear_displacement_mm", "residual_shear_stress_Pa",
                                   "peak_stress_ratio", "residual_stress_ratio", "source",
                                   "stress_measure", "residual_shear_stress_wall_Pa",
                                   "residual_shear_stress_upper_box_Pa", "residual_stress_xy_Pa")}
        for kind in ("peak", "residual"):
            fit = (fits or {}).get(("plane", kind))
            tau = row["%s_shear_stress_Pa" % kind]
            sigma = self.sigma_of(row, kind)
            if fit is None or sigma is None:
                continue
            predicted = fit["c_Pa"] + fit["tan_phi"] * sigma
            out["%s_line_at_sigma_Pa" % kind] = predicted
            out["%s_minus_line_Pa" % kind] = None if tau is None else tau - predicted
        return out

    def coulomb(self):
        """Everything coulomb.json holds."""
        fits, reason = self.fits()
        fits = fits or {}
        doc = {
            "sweep": self.path, "config": self.config,
            "normal_stress_kPa": self.spec.get("normal_stress_kPa"),
            "seeds": self.spec.get("seeds"),
            "stress_measure": sorted({r["stress_measure"] for r in self.rows}) or [STRESS_MEASURE],
            "sigma": "normal_stress_plane_Pa: the normal stress carried across the shear plane by "
                     "the contacts that cross it, mean over the residual window",
            "sigma_key": {"peak": self.sigma_key("peak"), "residual": self.sigma_key("residual")},
            "constant_height": self.constant_height,
            "peak_sigma_at_peak": fits.get(("plane_at_peak", "peak")),
            "confidence": CONFIDENCE,
            "fit": reason is None, "reason": reason,
            "peak": fits.get(("plane", "peak")), "residual": fits.get(("plane", "residual")),
            "against_nominal": {"peak": fits.get(("nominal", "peak")),
                                "residual": fits.get(("nominal", "residual")),
                                "note": "the same fit against the lid's nominal stress: what "
                                        "the plane carries beyond it (the upper bed's weight "
                                        "and the upper walls' friction, which grows with the "
                                        "stress) distorts both c and tan(phi); weight_term_Pa "
                                        "is the mean of sigma plane - sigma nominal over the "
                                        "runs, expected_c_*_Pa = c + tan(phi) weight_term_Pa "
                                        "of the plane fit, what c would be were that excess "
                                        "the same at every stress"},
            "levels": self.level_means(),
            "runs": self.rows,
            "missing_runs": self.missing,
            "self_weight": self.self_weight_summary(fits),
        }
        gaps = [r["normal_stress_plane_Pa"] - r["normal_stress_nominal_Pa"] for r in self.rows
                if r["normal_stress_plane_Pa"] is not None
                and r["normal_stress_nominal_Pa"] is not None]
        weight = float(np.mean(gaps)) if gaps else None
        doc["against_nominal"]["weight_term_Pa"] = weight
        for kind in ("peak", "residual"):
            fit = doc[kind]
            doc["against_nominal"]["expected_c_%s_Pa" % kind] = (
                None if fit is None or weight is None else fit["c_Pa"] + fit["tan_phi"] * weight)
        if self.self_weight_dir and not self.self_weight_runs:
            doc["self_weight_missing"] = self.self_weight_dir
        return doc
