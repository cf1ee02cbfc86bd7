"""Figures of a series of shear tests under normal load: the tau-sigma plane with the Coulomb
lines, dilatancy curves, and the shear stress three ways per stress level; and the shear stress
three ways of one run (or run set) for the single-run report."""

import numpy as np

from . import ensemble, style, sweep
from .figures_series import plot_band, suffix

PEAK_COLOUR = "#c0392b"
RESIDUAL_COLOUR = "#2471a3"
SELF_WEIGHT_COLOUR = "#1e8449"


def level_colours(n):
    """One colour per stress level, light to dark."""
    cmap = style.plt.get_cmap("viridis")
    return [cmap(0.1 + 0.75 * k / max(n - 1, 1)) for k in range(n)]


def _fit_text(fit, name):
    if fit is None:
        return "%s: no fit" % name
    text = "%s: c = %.3g Pa, tan phi = %.3f" % (name, fit["c_Pa"], fit["tan_phi"])
    if fit["tan_phi_ci95"] is not None:
        lo, hi = fit["tan_phi_ci95"]
        clo, chi = fit["c_ci95_Pa"]
        text += " [%.3f, %.3f], c in [%.3g, %.3g] Pa" % (lo, hi, clo, chi)
    text += ", phi = %.1f deg" % fit["phi_deg"]
    if fit.get("phi_ci95_deg") is not None:
        text += " [%.1f, %.1f]" % tuple(fit["phi_ci95_deg"])
    return text + ", R2 = %.4f" % fit["r2"]


def _draw_plane(ax, sw, fits, against):
    """Points, lines and CI bands of one panel: x the plane-carried or the nominal stress."""
    def sigma_of(row, kind):
        return sw.sigma_of(row, kind) if against == "plane" else row["normal_stress_nominal_Pa"]

    xs = [sigma_of(r, kind) for r in sw.rows + (sw.self_weight_rows if against == "plane" else [])
          for kind in ("peak", "residual")]
    x_max = max([x for x in xs if x is not None] + [1.0])
    grid = np.linspace(0.0, 1.08 * x_max, 200)
    for kind, colour, marker, fill in (("peak", PEAK_COLOUR, "o", PEAK_COLOUR),
                                       ("residual", RESIDUAL_COLOUR, "s", "none")):
        x = np.array([sigma_of(r, kind) if sigma_of(r, kind) is not None else np.nan
                      for r in sw.rows], dtype=float)
        y = np.array([r["%s_shear_stress_Pa" % kind] if r["%s_shear_stress_Pa" % kind] is not None
                      else np.nan for r in sw.rows], dtype=float)
        ax.plot(x / 1e3, y / 1e3, ls="none", marker=marker, ms=5, mfc=fill, mec=colour,
                label="%s, each run" % kind)
        fit = (fits or {}).get((against, kind))
        if fit is None:
            continue
        line, low, high = sweep.line_band(fit, grid)
        ax.plot(grid / 1e3, line / 1e3, color=colour, lw=1.2, label=_fit_text(fit, kind + " fit"))
        if low is not None:
            ax.fill_between(grid / 1e3, low / 1e3, high / 1e3, color=colour, alpha=0.15, lw=0,
                            label="95 %% confidence band of the %s line" % kind)
    if against == "plane":
        for kind, fill in (("peak", SELF_WEIGHT_COLOUR), ("residual", "none")):
            points = [(sigma_of(r, kind), r["%s_shear_stress_Pa" % kind])
                      for r in sw.self_weight_rows]
            points = [(x, y) for x, y in points if x is not None and y is not None]
            if points:
                x, y = np.array(points, dtype=float).T
                ax.plot(x / 1e3, y / 1e3, ls="none", marker="*", ms=13, mfc=fill,
                        mec=SELF_WEIGHT_COLOUR, label="self-weight case (%s), no lid" % kind)
    ax.set_xlim(0, grid[-1] / 1e3)
    ax.set_ylim(bottom=min(0.0, ax.get_ylim()[0]))
    ax.axhline(0, color="#888888", lw=0.6)
    ax.legend(loc="upper left", bbox_to_anchor=(0.0, -0.12), fontsize=7)


def tau_sigma(sw, fits):
    """Peak and residual shear stress against the normal stress carried across the shear plane
    (the fit) and, beside it, against the lid's nominal stress (a distorted line)."""
    fig, axes = style.new_figure(13, 5.5, 1, 2)
    _draw_plane(axes[0, 0], sw, fits, "plane")
    axes[0, 0].set_xlabel("normal stress carried across the shear plane, sigma (kPa)")
    axes[0, 0].set_ylabel("shear stress tau (kPa)")
    axes[0, 0].set_title("tau = c + sigma tan(phi), sigma carried across the shear plane")
    _draw_plane(axes[0, 1], sw, fits, "nominal")
    axes[0, 1].set_xlabel("nominal normal stress of the lid (kPa)")
    axes[0, 1].set_ylabel("shear stress tau (kPa)")
    axes[0, 1].set_title("the same runs against the lid's nominal stress:\nthe bed's weight "
                         "and the walls' friction distort the line")
    return fig


def _level_band(level, values_of):
    return ensemble.band(level.runs, values_of)


def dilatancy(sw):
    """Shear stress (the stress measure) and the lid's vertical displacement against the shear
    displacement, one curve per stress level (mean over the seeds, band +/- one s.d.)."""
    fig, axes = style.new_figure(9, 7.5, 2, 1, sharex=True)
    colours = level_colours(len(sw.levels))
    for level, colour in zip(sw.levels, colours):
        name = "%s (%d seed%s)" % (level.label(), len(level.runs), "" if len(level.runs) == 1
                                   else "s")
        plot_band(axes[0, 0], _level_band(level, lambda run: _kpa(run, sweep.STRESS_MEASURE)),
                  colour, "-", name)
        plot_band(axes[1, 0], _level_band(
            level, lambda run: 1e3 * run.shear("lid_displacement_m")
            if run.has("lid_displacement_m") else None), colour, "-", name)
    if sw.self_weight_runs:
        plot_band(axes[0, 0], ensemble.band(sw.self_weight_runs,
                                            lambda run: _kpa(run, sweep.STRESS_MEASURE)),
                  SELF_WEIGHT_COLOUR, "--", "self-weight case (no lid)")
    axes[0, 0].set_ylabel("shear stress across the plane (kPa)")
    axes[0, 0].set_title("Shear stress and dilatancy per normal stress level")
    # One legend, the lower panel's (the same levels and colours): in the upper one it hid curves
    # wherever it went.
    axes[1, 0].axhline(0, color="#888888", lw=0.6)
    axes[1, 0].set_ylabel("lid displacement, up positive (mm)")
    axes[1, 0].set_xlabel(style.DISPLACEMENT_LABEL)
    axes[1, 0].legend(loc="upper left")
    return fig


def _kpa(run, column):
    values, _ = sweep.stress_values(run, column)
    return None if values is None else values / 1e3


def _three_ways_panel(ax, runs_or_sets):
    handles = []
    for column, label, colour in sweep.STRESS_WAYS:
        for k, (runs, tag) in enumerate(runs_or_sets):
            ls = style.linestyle(k)
            handles.append(plot_band(ax, ensemble.band(runs, lambda run, c=column: _kpa(run, c)),
                                     colour, ls, label + tag))
    ax.axhline(0, color="#888888", lw=0.6)
    return [h for h in handles if h is not None]


def stress_three_ways(sw):
    """Small multiples, one per stress level and one for the self-weight case: the wall's, the
    upper box's and the plane's shear stress with the Love-Weber sigma_xy."""
    panels = [(level.label() + " nominal", level.runs) for level in sw.levels]
    if sw.self_weight_runs:
        panels.append(("self-weight case (no lid)", sw.self_weight_runs))
    cols = min(3, max(len(panels), 1))
    rows = int(np.ceil(len(panels) / cols)) if panels else 1
    fig, axes = style.new_figure(4.2 * cols, 3.3 * rows + 0.8, rows, cols, sharex=True)
    handles = []
    for k, (title, runs) in enumerate(panels):
        ax = axes[k // cols, k % cols]
        handles = _three_ways_panel(ax, [(runs, "")]) or handles
        ax.set_title(title)
        if k % cols == 0:
            ax.set_ylabel("shear stress (kPa)")
        if k + cols >= len(panels):  # nothing below it: its own x axis, labelled
            ax.set_xlabel(style.DISPLACEMENT_LABEL)
            ax.tick_params(labelbottom=True)
    for k in range(len(panels), rows * cols):
        axes[k // cols, k % cols].set_visible(False)
    # Below the whole figure: constrained layout leaves a figure legend alone, the saving's
    # tight bounding box takes it in (the "outside" places need matplotlib 3.7).
    fig.legend(handles=handles, labels=[h.get_label() for h in handles], loc="upper center",
               bbox_to_anchor=(0.5, 0.0), ncol=2)
    fig.suptitle("Shear stress three ways, with the Love-Weber stress of the bed "
                 "(mean over the seeds; with two seeds or more, a band of +/- one s.d.)")
    return fig


def stress_three_ways_sets(sets):
    """The single-run report's figure: the shear stress three ways of each run set (the main one
    solid, compared ones dashed) with the Love-Weber sigma_xy. Runs written without the *_Pa
    columns have the wall's and the plane's stresses derived from the force columns."""
    fig, axes = style.new_figure(9, 5.2)
    ax = axes[0, 0]
    handles = _three_ways_panel(ax, [(rs.runs, suffix(rs, sets)) for rs in sets])
    derived = sorted({source for rs in sets for run in rs.runs
                      for column, _, _ in sweep.STRESS_WAYS
                      for source in [sweep.stress_values(run, column)[1]]
                      if source is not None and source != column})
    ax.set_xlabel(style.DISPLACEMENT_LABEL)
    ax.set_ylabel("shear stress (kPa)")
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
    ax.set_title("Shear stress three ways, with the Love-Weber stress of the bed"
                 + ("\n(derived: %s)" % "; ".join(derived) if derived else ""))
    return fig
