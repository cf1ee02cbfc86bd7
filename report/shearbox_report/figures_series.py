"""Figures of the time series against shear displacement: Figs 7-9 of the paper and the energy
budget. Each takes a list of run sets (the main one first, then any compared ones): a set's
curve is its mean with a band of spread over its seeds, sets differ by line style."""

import numpy as np

from . import claims, style

BAND_ALPHA = 0.2


def plot_band(ax, band, colour, ls, label):
    d, mean, low, high = band
    if mean is None:
        return None
    line, = ax.plot(d, mean, color=colour, ls=ls, lw=1.0, label=label)
    if low is not None:
        ax.fill_between(d, low, high, color=colour, alpha=BAND_ALPHA, lw=0)
    return line


def mark_failure(ax, runset, ls):
    """f as a vertical line; over an ensemble the mean f, with the seeds' range shaded."""
    fs = runset.failures_found_mm()
    if not len(fs):
        return
    ax.axvline(runset.mean_failure_mm(), color="#888888", ls=ls, lw=0.9)
    if len(fs) > 1:
        ax.axvspan(fs.min(), fs.max(), color="#888888", alpha=0.1, lw=0)


def suffix(runset, sets):
    """Legend suffix naming the set, only when there is more than one set or it is an ensemble."""
    if len(sets) == 1 and not runset.is_ensemble:
        return ""
    return " [%s]" % runset.label()


def fig7(sets):
    """Contact-force sums of the upper and the lower box against shear displacement."""
    fig, axes = style.new_figure(9, 4.5)
    ax = axes[0, 0]
    for k, rs in enumerate(sets):
        ls = style.linestyle(k)
        plot_band(ax, rs.column_band("contact_force_sum_upper_N_per_m"), style.COLOURS["upper"],
                  ls, "upper box" + suffix(rs, sets))
        plot_band(ax, rs.column_band("contact_force_sum_lower_N_per_m"), style.COLOURS["lower"],
                  ls, "lower box" + suffix(rs, sets))
        mark_failure(ax, rs, ls)
    ax.set_xlabel(style.DISPLACEMENT_LABEL)
    ax.set_ylabel("sum of contact forces (N/m)")
    ax.legend()
    ax.set_title("Fig. 7: changes in the sum of contact forces (grey line: critical failure f)")
    return fig


def fig8(sets):
    """The upper-box sum beside its contact count and its porosity (fixed window), with the
    claim-5 window [f - INTERLOCK_WINDOW_MM, f] shaded."""
    fig, axes = style.new_figure(9, 7, 2, 1, sharex=True)
    for row, (column, colour, name) in enumerate((
            ("contacts_upper", style.COLOURS["contacts"], "upper-box contacts"),
            ("porosity_upper", style.COLOURS["porosity"], "upper-box porosity (fixed window)"))):
        ax = axes[row, 0]
        twin = ax.twinx()
        handles = []
        for k, rs in enumerate(sets):
            ls = style.linestyle(k)
            handles.append(plot_band(ax, rs.column_band("contact_force_sum_upper_N_per_m"),
                                     style.COLOURS["upper"], ls, "upper sum" + suffix(rs, sets)))
            handles.append(plot_band(twin, rs.column_band(column), colour, ls,
                                     name + suffix(rs, sets)))
            if column == "porosity_upper" and k == 0:
                # DESIGN.md section 3: the window following the surface is shown beside it.
                handles.append(plot_band(twin, rs.column_band("porosity_upper_moving"), "#82e0aa",
                                         ls, "upper-box porosity (moving window)"))
            mark_failure(ax, rs, ls)
        f = sets[0].mean_failure_mm()  # the f line's (mark_failure)
        if np.isfinite(f):
            ax.axvspan(max(f - claims.INTERLOCK_WINDOW_MM, 0), f, color="#f5b041", alpha=0.15, lw=0)
        ax.set_ylabel("upper sum of contact forces (N/m)", color=style.COLOURS["upper"])
        twin.set_ylabel(name + (" (-)" if "porosity" in column else " (count)"), color=colour)
        twin.grid(False)
        # On the twin, which is drawn last: on `ax` its curves ran over the legend.
        twin.legend(handles=[h for h in handles if h is not None], loc="upper left", framealpha=0.9)
    axes[1, 0].set_xlabel(style.DISPLACEMENT_LABEL)
    axes[0, 0].set_title("Fig. 8: sum of contact forces and interlocking in the upper box "
                         "(shaded: [f - %g mm, f])" % claims.INTERLOCK_WINDOW_MM)
    return fig


def fig9(sets):
    """Shear force and the upper-box sum on one displacement axis, with the Love-Weber wall force
    estimate and the force across the shear plane; the sum on the left axis, forces on one wall
    on the right, because the sum over thousands of contacts is bound to be far larger."""
    fig, axes = style.new_figure(9, 4.8)
    ax = axes[0, 0]
    twin = ax.twinx()
    handles = []
    for k, rs in enumerate(sets):
        ls = style.linestyle(k)
        tag = suffix(rs, sets)
        handles.append(plot_band(ax, rs.column_band("contact_force_sum_upper_N_per_m"),
                                 style.COLOURS["upper"], ls, "upper sum of contact forces" + tag))
        handles.append(plot_band(twin, rs.column_band("shear_force_N_per_m"),
                                 style.COLOURS["shear"], ls, "shear force (right wall)" + tag))
        handles.append(plot_band(twin, rs.band(claims.love_weber_force), style.COLOURS["love_weber"],
                                 ls, "Love-Weber sigma_xx x bed height" + tag))
        handles.append(plot_band(twin, rs.column_band("balance_plane_fx_N_per_m"),
                                 style.COLOURS["plane"], ls, "force across the shear plane" + tag))
        mark_failure(ax, rs, ls)
    ax.set_xlabel(style.DISPLACEMENT_LABEL)
    ax.set_ylabel("upper sum of contact forces (N/m)", color=style.COLOURS["upper"])
    twin.set_ylabel("horizontal force (N/m)")
    twin.grid(False)
    # Below the axes: the four curves fill the plot, a legend inside would hide one.
    ax.legend(handles=[h for h in handles if h is not None], loc="upper center",
              bbox_to_anchor=(0.5, -0.14), ncol=2)
    ax.set_title("Fig. 9: sum of contact forces in the upper box and shear force")
    return fig


ENERGY_TERMS = [
    ("energy_wall_work_J_per_m", "work of the walls", "#000000"),
    ("energy_dissipated_slip_J_per_m", "dissipated: slider slip", "#c0392b"),
    ("energy_dissipated_normal_J_per_m", "dissipated: normal dashpots", "#2471a3"),
    ("energy_dissipated_tangential_J_per_m", "dissipated: tangential dashpots", "#17a589"),
    ("energy_lost_at_opening_J_per_m", "lost at opening", "#7d3c98"),
    ("energy_gravitational_J_per_m", "change: gravitational", "#d68910"),
    ("energy_elastic_J_per_m", "change: elastic", "#e84393"),
    ("energy_kinetic_J_per_m", "change: kinetic", "#5d6d7e"),
    ("energy_residual_J_per_m", "closing error", "#aaaaaa"),
]


def since_shear_start(column):
    """A cumulative or state energy counted from the start of shear (the last row before it, of
    consolidation or, with a lid, loading), so the curves show where the boxes' work in the shear
    stage goes."""
    def values(run):
        if not run.has(column):
            return None
        shear = run.stage_mask("shear")
        start = np.flatnonzero(~shear)
        origin = run.series[column][start[-1]] if len(start) else run.series[column][shear][0]
        return run.series[column][shear] - origin
    return values


def energy_budget(sets):
    fig, axes = style.new_figure(9, 5)
    ax = axes[0, 0]
    for k, rs in enumerate(sets):
        ls = style.linestyle(k)
        for column, name, colour in ENERGY_TERMS:
            plot_band(ax, rs.band(since_shear_start(column)), colour, ls,
                      name if k == 0 else None)
    ax.set_xlabel(style.DISPLACEMENT_LABEL)
    ax.set_ylabel("energy since the start of shear (J/m)")
    ax.legend(loc="upper left", ncol=2)
    styles = ", ".join("%s %s" % ({"-": "solid", "--": "dashed", ":": "dotted", "-.": "dash-dot"}[
        style.linestyle(k)], rs.label()) for k, rs in enumerate(sets)) if len(sets) > 1 else ""
    ax.set_title("Energy budget of the shear stage: where the boxes' work goes"
                 + ("\n" + styles if styles else ""))
    return fig
