"""The seven claims of DESIGN.md section 4, each decided by the test written there.

Every claim has a pure function on arrays (`*_test`) that returns (measured, threshold, holds),
and a wrapper `claimN(run)` that takes the arrays out of a loaded run. `evaluate(run)` gives the
seven results as dicts in the order and shape claims.json holds them.
"""

import numpy as np

from . import snapshots, stats


SURFACE_COLUMNS = 3            # claim 1: columns averaged at each wall
WALL_MARGIN_DIAMETERS = 2      # claim 2: grains kept this far from the side walls
FIT_STEP_MM = 1.0              # claim 2: fit window
BURST_FACTOR = 10.0            # claim 3: p95 speed above this times its shear-stage median
NEAR_WALL_DIAMETERS = 10       # claim 3
NEAR_WALL_FRACTION = 2.0 / 3.0 # claim 3
DROP_WINDOW_MM = 0.2           # claim 4: the failure's drop is found within this much shear, unless
                               # summary.json gives the run's own (failure_window_mm)
DROP_FRACTION = 0.10           # claim 4
PEAK_TOLERANCE_MM = 0.01       # claim 4: the peak at f is the highest row within this of f
EDGE_MM = stats.EDGE_MM        # window edges: displacements like 2.37 - 0.87 are not exact
INTERLOCK_WINDOW_MM = 0.87     # claim 5: the paper's 1.5 to 2.37 mm
SIGNIFICANCE = 2.0             # claim 5: standard errors
R_RAW = 0.7                    # claim 6
R_DETRENDED = 0.3              # claim 6
CROSSING_WINDOW_MM = 0.5       # claim 7
END_DROP_SHARE = 0.5           # claim 4's note: the run ends in a drop of this share of f's or more
RINGING_MM, RINGING_RATIO = 0.4, 2.0  # claim 4's note: the first 0.4 mm's kinetic energy over the rest's
# Claim 7's rates are counts over spans that sum the rows' displacements, so two windows of 0.5 mm
# each come out a few 1e-12 mm apart: equal counts must not make one rate "exceed" the other.
RATE_TOLERANCE = 1e-9          # relative

# The claims as the report states them, with the thresholds the tests apply.
CLAIMS = {
    1: "Free surface: after 4 mm the surface has dropped at the left wall and risen at the right "
       "wall, each by at least one grain radius against 0 mm.",
    2: "Convective flow: the upper bed's vertical displacement over each %g mm of shear, fitted as "
       "dy = a + b x, has b > 0 every time (right side rises, left side sinks)." % FIT_STEP_MM,
    3: "Failure near both side walls: at least %.3g %% of the velocity bursts have their fastest "
       "grains within %g diameters of a side wall, and each wall has at least one."
       % (100 * NEAR_WALL_FRACTION, NEAR_WALL_DIAMETERS),
    4: "Critical failure: before f the upper-box contact-force sum rises and the lower-box sum "
       "falls, and the drop at f is at least %g %%." % (100 * DROP_FRACTION),
    5: "Loss of interlocking before the failure: over [f - %g mm, f] the upper contact count "
       "falls, the upper porosity rises and the upper contact-force sum rises, each beyond %g "
       "AR(1)-corrected standard errors." % (INTERLOCK_WINDOW_MM, SIGNIFICANCE),
    6: "Shear force follows the upper-box contact-force sum: Pearson r > %g, and r > %g with "
       "the linear trends removed." % (R_RAW, R_DETRENDED),
    7: "After the failure grains pass from the upper into the lower box: the net downward "
       "crossing rate over (f, f + %g mm] exceeds that over (f - %g mm, f]."
       % (CROSSING_WINDOW_MM, CROSSING_WINDOW_MM),
}


def result(claim_id, measured, threshold, holds, note=""):
    return {"id": claim_id, "claim": CLAIMS[claim_id], "measured": measured,
            "threshold": threshold, "holds": bool(holds), "note": note}


# --- 1. free surface ----------------------------------------------------------------------------
def surface_test(x0, h0, x4, h4, radius_m):
    """Mean surface of the 3 columns nearest each wall, at 0 mm and 4 mm."""
    o0, o4 = np.argsort(x0), np.argsort(x4)
    left0 = float(np.mean(np.asarray(h0)[o0[:SURFACE_COLUMNS]]))
    right0 = float(np.mean(np.asarray(h0)[o0[-SURFACE_COLUMNS:]]))
    left4 = float(np.mean(np.asarray(h4)[o4[:SURFACE_COLUMNS]]))
    right4 = float(np.mean(np.asarray(h4)[o4[-SURFACE_COLUMNS:]]))
    drop_left = left0 - left4
    rise_right = right4 - right0
    measured = {"left_0mm_m": left0, "left_end_m": left4, "right_0mm_m": right0,
                "right_end_m": right4, "left_drop_m": drop_left, "right_rise_m": rise_right}
    threshold = {"left_drop_m": ">= %g (one radius)" % radius_m,
                 "right_rise_m": ">= %g (one radius)" % radius_m, "radius_m": radius_m}
    return measured, threshold, drop_left >= radius_m and rise_right >= radius_m


def _columns_in_upper_box(surface, geometry):
    """Columns whose centre lies between the upper box's walls and that have a surface (the
    walls the claim speaks of are the upper box's, which do not move)."""
    x, h = surface["x_m"], surface["surface_y_m"]
    keep = np.isfinite(x) & np.isfinite(h) & (x >= geometry.left_x_m) & (x <= geometry.right_x_m)
    return x[keep], h[keep]


def claim1(run):
    first, end = snapshots.nearest(run, 0.0), snapshots.last(run)
    s0 = run.surface(first) if first is not None else None
    s4 = run.surface(end) if end is not None else None
    radius = run.geometry.radius_m
    if s0 is None or s4 is None or len(s0["x_m"]) < 2 * SURFACE_COLUMNS:
        return result(1, {}, {"radius_m": radius}, False, "no surface at 0 mm or at the end")
    g = run.geometry
    x0, h0 = _columns_in_upper_box(s0, g)
    x4, h4 = _columns_in_upper_box(s4, g)
    if min(len(x0), len(x4)) < 2 * SURFACE_COLUMNS:
        return result(1, {}, {"radius_m": radius}, False, "too few surface columns in the box")
    measured, threshold, holds = surface_test(x0, h0, x4, h4, radius)
    measured["snapshot_0mm"] = first
    measured["snapshot_end"] = end
    measured["end_displacement_mm"] = snapshots.displacement_of(run, end)
    return result(1, measured, threshold, holds)


# --- 2. convective flow -------------------------------------------------------------------------
def convective_slope(x, dy):
    """b of dy = a + b x over the kept grains, with its plain standard error."""
    if len(x) < 3 or np.ptp(x) == 0:
        return float("nan"), float("nan")
    _, b, residuals = stats.linear_fit(x, dy)
    se = float(np.sqrt(np.sum(residuals ** 2) / (len(x) - 2) / np.sum((x - x.mean()) ** 2)))
    return float(b), se


def convective_test(slopes):
    """b > 0 in every 1 mm window (and at least one window)."""
    holds = len(slopes) > 0 and all(np.isfinite(s) and s > 0 for s in slopes)
    return {"b_per_window": slopes}, {"b": "> 0 in every window"}, holds


def upper_bed_displacements(run, start, end):
    """x at the start and dy over [start, end] of the upper-bed grains kept by claim 2: centre
    above the shear plane at both ends, at least 2 diameters from the upper box's side walls."""
    a, b = run.grains(start), run.grains(end)
    if a is None or b is None:
        return np.array([]), np.array([])
    _, ia, ib = snapshots.match(a, b)
    g = run.geometry
    margin = WALL_MARGIN_DIAMETERS * g.diameter_m
    xa, ya, yb = a["x_m"][ia], a["y_m"][ia], b["y_m"][ib]
    xb = b["x_m"][ib]
    keep = ((ya > g.shear_plane_y_m) & (yb > g.shear_plane_y_m)
            & (xa >= g.left_x_m + margin) & (xa <= g.right_x_m - margin)
            & (xb >= g.left_x_m + margin) & (xb <= g.right_x_m - margin))
    return xa[keep], (yb - ya)[keep]


def claim2(run):
    end = snapshots.last(run)
    if end is None:
        return result(2, {}, {"b": "> 0 in every window"}, False, "no snapshots")
    total = snapshots.displacement_of(run, end)
    windows = int(np.floor(total / FIT_STEP_MM + 1e-6))
    slopes, errors, spans, grains = [], [], [], []
    for k in range(windows):
        lo, hi = k * FIT_STEP_MM, (k + 1) * FIT_STEP_MM
        start, stop = snapshots.nearest(run, lo), snapshots.nearest(run, hi)
        x, dy = upper_bed_displacements(run, start, stop)
        b, se = convective_slope(x, dy)
        slopes.append(b)
        errors.append(se)
        grains.append(int(len(x)))
        spans.append([snapshots.displacement_of(run, start), snapshots.displacement_of(run, stop)])
    measured, threshold, holds = convective_test(slopes)
    measured.update(b_standard_error=errors, window_mm=spans, grains_per_window=grains,
                    b_unit="m of dy per m of x")
    note = "" if windows else "the run sheared less than 1 mm"
    return result(2, measured, threshold, holds, note)


# --- 3. failure near both side walls ------------------------------------------------------------
def burst_test(d, p95, cx, left_x, right_x, diameter):
    """Bursts are runs of intervals with p95 above 10 x its median; each burst sits at its
    interval of largest p95, where its fastest grains' centroid is."""
    d, p95, cx = (np.asarray(v, dtype=float) for v in (d, p95, cx))
    median = float(np.nanmedian(p95)) if len(p95) else float("nan")
    limit = BURST_FACTOR * median
    near = NEAR_WALL_DIAMETERS * diameter
    bursts = []
    for first, last in stats.runs(p95 > limit):
        peak = first + int(np.nanargmax(p95[first:last + 1]))
        x = float(cx[peak])
        to_left, to_right = x - left_x, right_x - x
        wall = "none"
        if min(to_left, to_right) <= near:
            wall = "left" if to_left <= to_right else "right"
        bursts.append({"from_mm": float(d[first]), "to_mm": float(d[last]),
                       "peak_mm": float(d[peak]), "p95_m_per_s": float(p95[peak]),
                       "x_m": x, "wall": wall})
    n = len(bursts)
    left = sum(b["wall"] == "left" for b in bursts)
    right = sum(b["wall"] == "right" for b in bursts)
    fraction = (left + right) / n if n else float("nan")
    measured = {"median_p95_m_per_s": median, "burst_limit_m_per_s": limit, "bursts": n,
                "near_left": left, "near_right": right, "near_wall_fraction": fraction,
                "burst_list": bursts}
    threshold = {"burst": "p95 > %g x median" % BURST_FACTOR,
                 "near_wall_m": near, "near_wall_fraction": ">= %.4g" % NEAR_WALL_FRACTION,
                 "near_left": ">= 1", "near_right": ">= 1"}
    holds = n > 0 and fraction >= NEAR_WALL_FRACTION - 1e-12 and left >= 1 and right >= 1
    return measured, threshold, holds


def claim3(run):
    needed = ("fast_speed_p95_m_per_s", "fast_centroid_x_m")
    if not all(run.has(c) for c in needed):
        return result(3, {}, {}, False, "timeseries lacks fast_speed_p95_m_per_s/fast_centroid_x_m")
    g = run.geometry
    measured, threshold, holds = burst_test(
        run.shear("shear_displacement_mm"), run.shear("fast_speed_p95_m_per_s"),
        run.shear("fast_centroid_x_m"), g.left_x_m, g.right_x_m, g.diameter_m)
    return result(3, measured, threshold, holds)


# --- 4. critical failure ------------------------------------------------------------------------
def failure_from_series(d, upper, window_mm=DROP_WINDOW_MM):
    """The critical failure recomputed from the time series: the largest drop of the upper sum
    within window_mm, at the peak that precedes it."""
    if len(d) < 2:
        return {"f_mm": float("nan"), "drop_N_per_m": float("nan"), "drop_fraction": float("nan")}
    peak, drop, trough = stats.largest_drop(d, upper, window_mm)
    return {"f_mm": float(d[peak]), "drop_N_per_m": drop,
            "drop_fraction": drop / upper[peak] if upper[peak] else float("nan"),
            "trough_mm": float(d[trough])}


def drop_at(d, upper, f, window_mm=DROP_WINDOW_MM):
    """The drop at a given f: from the highest row within 0.01 mm of f (always including the row
    nearest f) to the lowest value in the window_mm after it."""
    near = np.abs(d - f) <= PEAK_TOLERANCE_MM
    near[int(np.argmin(np.abs(d - f)))] = True
    candidates = np.flatnonzero(near)
    peak = int(candidates[np.argmax(upper[candidates])])
    drop, trough = stats.drop_after(d, upper, peak, window_mm)
    fraction = drop / upper[peak] if upper[peak] else float("nan")
    return {"peak_mm": float(d[peak]), "peak_N_per_m": float(upper[peak]),
            "drop_N_per_m": drop, "drop_fraction": float(fraction), "trough_mm": float(d[trough])}


def critical_failure_test(d, upper, lower, f, window_mm=DROP_WINDOW_MM):
    d, upper, lower = (np.asarray(v, dtype=float) for v in (d, upper, lower))
    before = (d <= f + EDGE_MM) & np.isfinite(upper) & np.isfinite(lower)
    slope_upper = slope_lower = float("nan")
    if before.sum() >= 2 and np.ptp(d[before]) > 0:
        slope_upper = stats.linear_fit(d[before], upper[before])[1]
        slope_lower = stats.linear_fit(d[before], lower[before])[1]
    drop = drop_at(d, upper, f, window_mm)
    measured = {"f_mm": f, "slope_upper_N_per_m_per_mm": float(slope_upper),
                "slope_lower_N_per_m_per_mm": float(slope_lower), **drop}
    threshold = {"slope_upper_N_per_m_per_mm": "> 0", "slope_lower_N_per_m_per_mm": "< 0",
                 "drop_fraction": ">= %g" % DROP_FRACTION}
    holds = slope_upper > 0 and slope_lower < 0 and drop["drop_fraction"] >= DROP_FRACTION
    return measured, threshold, holds


def failure_mm(run):
    """f: summary.json critical_failure.shear_displacement_mm, else recomputed from the series."""
    f = run.failure_mm()
    if f is None:
        f = failure_from_series(run.shear("shear_displacement_mm"), run.shear("contact_force_sum_upper_N_per_m"),
                                run.failure_window_mm(DROP_WINDOW_MM))["f_mm"]
    return f


def failure_trough_mm(run):
    """Where the drop at f ends: its lowest row within the run's window after f (the bed figures
    draw the failure between f and it)."""
    return drop_at(run.shear("shear_displacement_mm"), run.shear("contact_force_sum_upper_N_per_m"),
                   failure_mm(run), run.failure_window_mm(DROP_WINDOW_MM))["trough_mm"]


def claim4(run):
    d = run.shear("shear_displacement_mm")
    upper = run.shear("contact_force_sum_upper_N_per_m")
    lower = run.shear("contact_force_sum_lower_N_per_m")
    window = run.failure_window_mm(DROP_WINDOW_MM)
    recomputed = failure_from_series(d, upper, window)
    f = failure_mm(run)
    measured, threshold, holds = critical_failure_test(d, upper, lower, f, window)
    measured["window_mm"] = window
    measured["f_source"] = "summary.json" if run.failure_mm() is not None else "timeseries"
    measured["f_recomputed_mm"] = recomputed["f_mm"]
    measured["drop_fraction_recomputed"] = recomputed["drop_fraction"]
    agree = abs(recomputed["f_mm"] - f) <= window
    measured["f_agrees_with_timeseries"] = bool(agree)
    summary_drop = run.summary.get("critical_failure", {}).get("drop_fraction")
    if summary_drop is not None:
        measured["drop_fraction_summary"] = summary_drop
    notes = [] if agree else ["summary.json f = %.3f mm but the time series' largest drop is at "
                              "%.3f mm" % (f, recomputed["f_mm"])]
    # The paper has the upper sum at its largest at the failure: reported, not tested (DESIGN.md
    # tests the slopes before f and the drop).
    top = int(np.nanargmax(upper)) if len(upper) else 0
    measured["upper_max_mm"] = float(d[top]) if len(d) else float("nan")
    measured["upper_max_N_per_m"] = float(upper[top]) if len(upper) else float("nan")
    if len(d) and abs(d[top] - measured["peak_mm"]) > window:
        notes.append("the upper sum is largest at %.3f mm (%.4g N/m), not at f (%.4g N/m): the paper "
                     "has its maximum at the failure" % (d[top], upper[top], measured["peak_N_per_m"]))
    # A bed still ringing from its consolidation (the paper's 1 s does not bring it to rest)
    # tilts the first slopes: reported, not tested.
    if run.has("kinetic_energy_J_per_m"):
        ringing = start_ringing(d, run.shear("kinetic_energy_J_per_m"))
        measured["kinetic_start_ratio"] = ringing
        if ringing > RINGING_RATIO:
            notes.append("the bed still rings from its consolidation as the shear starts: its kinetic "
                         "energy over the first %.1f mm is %.1f times its median over the rest of "
                         "the shear" % (RINGING_MM, ringing))
    end = ending_drop(d, upper, window)
    measured.update(end)
    if end["drop_at_end_N_per_m"] >= END_DROP_SHARE * measured["drop_N_per_m"] > 0:
        notes.append("the run ends while the upper sum falls: %.3g N/m (%.1f %%) since %.3f mm, "
                     "%.0f %% of the drop at f, so f could move if the shear went on"
                     % (end["drop_at_end_N_per_m"], 100 * end["drop_at_end_fraction"],
                        end["drop_at_end_from_mm"],
                        100 * end["drop_at_end_N_per_m"] / measured["drop_N_per_m"]))
    return result(4, measured, threshold, holds, "; ".join(notes))


def start_ringing(d, kinetic):
    """Mean kinetic energy over the first RINGING_MM of shear over its median after that (nan
    without rows on both sides)."""
    d, kinetic = np.asarray(d, dtype=float), np.asarray(kinetic, dtype=float)
    early, late = kinetic[d <= RINGING_MM + EDGE_MM], kinetic[d > RINGING_MM + EDGE_MM]
    if not len(early) or not len(late) or not np.median(late) > 0:
        return float("nan")
    return float(np.mean(early) / np.median(late))


def ending_drop(d, upper, window_mm=DROP_WINDOW_MM):
    """How far the upper sum has fallen at the last row from its highest row in the last
    window_mm of shear: a failure under way when the run ends, which the search for the
    largest drop cannot judge whole."""
    d, upper = np.asarray(d, dtype=float), np.asarray(upper, dtype=float)
    if len(d) < 2:
        return {"drop_at_end_N_per_m": 0.0, "drop_at_end_fraction": 0.0,
                "drop_at_end_from_mm": float(d[-1]) if len(d) else float("nan")}
    tail = np.flatnonzero(d >= d[-1] - window_mm - EDGE_MM)
    peak = int(tail[np.argmax(upper[tail])])
    drop = float(upper[peak] - upper[-1])
    return {"drop_at_end_N_per_m": drop,
            "drop_at_end_fraction": drop / upper[peak] if upper[peak] else float("nan"),
            "drop_at_end_from_mm": float(d[peak])}


# --- 5. loss of interlocking --------------------------------------------------------------------
def interlocking_test(d, contacts, porosity, upper, f):
    d = np.asarray(d, dtype=float)
    start = max(f - INTERLOCK_WINDOW_MM, 0.0)
    window = (d >= start - EDGE_MM) & (d <= f + EDGE_MM)
    fits = {name: stats.slope_with_ar1_error(d[window], np.asarray(v, dtype=float)[window])
            for name, v in (("contacts_upper", contacts), ("porosity_upper", porosity),
                            ("contact_force_sum_upper", upper))}
    signs = {"contacts_upper": -1, "porosity_upper": +1, "contact_force_sum_upper": +1}
    verdicts = {name: bool(np.sign(fit["slope"]) == signs[name]
                           and abs(fit["t"]) >= SIGNIFICANCE)
                for name, fit in fits.items()}
    measured = {"window_mm": [start, f], "rows": int(window.sum())}
    for name, fit in fits.items():
        measured[name] = {"slope_per_mm": fit["slope"], "se_ar1": fit["se"], "t": fit["t"],
                          "rho": fit["rho"], "n": fit["n"], "n_eff": fit["n_eff"],
                          "right_sign": bool(np.sign(fit["slope"]) == signs[name]),
                          "significant": verdicts[name]}
    t = "|t| >= %g" % SIGNIFICANCE
    threshold = {"contacts_upper": "slope < 0, " + t, "porosity_upper": "slope > 0, " + t,
                 "contact_force_sum_upper": "slope > 0, " + t,
                 "se": "AR(1): n_eff = n (1 - rho) / (1 + rho)"}
    return measured, threshold, all(verdicts.values())


def claim5(run):
    measured, threshold, holds = interlocking_test(
        run.shear("shear_displacement_mm"), run.shear("contacts_upper"),
        run.shear("porosity_upper"), run.shear("contact_force_sum_upper_N_per_m"), failure_mm(run))
    return result(5, measured, threshold, holds)


# --- 6. shear force follows the upper sum -------------------------------------------------------
def correlation_test(d, shear_force, upper):
    d, shear_force, upper = (np.asarray(v, dtype=float) for v in (d, shear_force, upper))
    ok = np.isfinite(d) & np.isfinite(shear_force) & np.isfinite(upper)
    d, shear_force, upper = d[ok], shear_force[ok], upper[ok]
    r = stats.pearson(shear_force, upper)
    r_detrended = stats.pearson(stats.detrended(d, shear_force), stats.detrended(d, upper))
    measured = {"r": r, "r_detrended": r_detrended,
                "mean_shear_force_N_per_m": float(np.mean(shear_force)),
                "mean_upper_sum_N_per_m": float(np.mean(upper)),
                "ratio_shear_force_to_upper_sum": float(np.mean(shear_force) / np.mean(upper))
                if np.mean(upper) else float("nan")}
    threshold = {"r": "> %g" % R_RAW, "r_detrended": "> %g" % R_DETRENDED}
    return measured, threshold, bool(r > R_RAW and r_detrended > R_DETRENDED)


def upper_bed_height_m(run):
    """Height of the upper bed at the start of shear: mean free surface above the shear plane."""
    first = snapshots.nearest(run, 0.0)
    surface = run.surface(first) if first is not None else None
    if surface is None:
        return float("nan")
    return float(np.mean(surface["surface_y_m"]) - run.geometry.shear_plane_y_m)


def love_weber_force(run):
    """sigma_xx of the upper window times the upper bed's height: the wall force the stress in
    the bed implies (DESIGN.md claim 6), per time-series row of the shear stage."""
    if not run.has("stress_xx_Pa"):
        return None
    return run.shear("stress_xx_Pa") * upper_bed_height_m(run)


def claim6(run):
    d = run.shear("shear_displacement_mm")
    measured, threshold, holds = correlation_test(
        d, run.shear("shear_force_N_per_m"), run.shear("contact_force_sum_upper_N_per_m"))
    # Reported beside the test, not tested (DESIGN.md: "much smaller" is bound to hold).
    if run.has("balance_plane_fx_N_per_m"):
        measured["mean_plane_force_N_per_m"] = float(np.mean(run.shear("balance_plane_fx_N_per_m")))
    lw = love_weber_force(run)
    if lw is not None:
        measured["upper_bed_height_m"] = upper_bed_height_m(run)
        measured["mean_love_weber_N_per_m"] = float(np.mean(lw))
    return result(6, measured, threshold, holds)


# --- 7. grains pass down after the failure ------------------------------------------------------
def crossing_rate(d, net, lo, hi):
    """Net downward crossings over rows ending in (lo, hi], per mm, their count and the shear
    those rows cover; each row covers the shear from the previous row's displacement (0 for the
    first)."""
    d = np.asarray(d, dtype=float)
    widths = np.diff(np.concatenate([[0.0], d]))
    rows = (d > lo + EDGE_MM) & (d <= hi + EDGE_MM)
    span = float(np.sum(widths[rows]))
    count = float(np.sum(np.asarray(net)[rows]))
    return (count / span if span > 0 else float("nan")), count, span


def crossing_test(d, down, up, f):
    net = np.asarray(down, dtype=float) - np.asarray(up, dtype=float)
    before, net_before, span_before = crossing_rate(d, net, f - CROSSING_WINDOW_MM, f)
    after, net_after, span_after = crossing_rate(d, net, f, f + CROSSING_WINDOW_MM)
    measured = {"f_mm": f, "net_down_per_mm_before": before, "net_down_per_mm_after": after,
                "net_down_before": net_before, "net_down_after": net_after,
                "span_before_mm": span_before, "span_after_mm": span_after}
    threshold = {"net_down_per_mm_after": "> net_down_per_mm_before (beyond round-off)"}
    holds = after > before + RATE_TOLERANCE * max(abs(before), abs(after))
    return measured, threshold, bool(holds)


def claim7(run):
    measured, threshold, holds = crossing_test(
        run.shear("shear_displacement_mm"), run.shear("crossed_down"), run.shear("crossed_up"),
        failure_mm(run))
    return result(7, measured, threshold, holds)


CLAIM_FUNCTIONS = (claim1, claim2, claim3, claim4, claim5, claim6, claim7)


def evaluate(run):
    """The seven claims of one run; a claim whose data are missing does not hold, with a note."""
    out = []
    for claim_id, function in enumerate(CLAIM_FUNCTIONS, start=1):
        try:
            out.append(function(run))
        except (KeyError, ValueError, IndexError) as error:
            out.append(result(claim_id, {}, {}, False, "cannot test: %s: %s"
                              % (type(error).__name__, error)))
    return out
