"""Figures of the bed itself, from the snapshots of one run: Figs 3-6 of the paper, the free
surface profiles and the grains' displacement loci. Disks are drawn as circles of their true
radius, in mm."""

import numpy as np
from matplotlib.collections import EllipseCollection, LineCollection

from . import claims, snapshots, style

MM = 1e3  # the figures are in mm, the files in m


def draw_disks(ax, grains, colours, alpha=1.0):
    """Each grain as a filled circle of its radius (EllipseCollection in data units)."""
    xy = np.column_stack([grains["x_m"], grains["y_m"]]) * MM
    size = 2 * grains["radius_m"] * MM
    disks = EllipseCollection(size, size, np.zeros(len(size)), units="xy", offsets=xy,
                              offset_transform=ax.transData, facecolors=colours,
                              edgecolors="none", alpha=alpha)
    ax.add_collection(disks)


def draw_box(ax, geometry, shear_mm):
    """The box's walls with the lower box moved by shear_mm: upper box fixed, lips at the plane.
    The upper box's lip leads the shear and the lower box's trails it (mirrored for -x)."""
    g = geometry
    left, right = g.left_x_m * MM, g.right_x_m * MM
    plane, top = g.shear_plane_y_m * MM, g.height_m * MM
    s, lip = g.direction * shear_mm, g.lip_length_m * MM
    lead, trail = (right, left) if g.direction > 0 else (left, right)
    out = g.direction * lip  # outward from the leading wall
    lines = [
        [(left, plane), (left, top)], [(right, plane), (right, top)],             # upper box
        [(lead, plane), (lead + out, plane)],                                     # its lip
        [(left + s, plane), (left + s, 0), (right + s, 0), (right + s, plane)],   # lower box
        [(trail + s, plane), (trail + s - out, plane)],                           # its lip
    ]
    ax.add_collection(LineCollection(lines, colors=style.WALL_COLOUR, linewidths=1.2))


def frame(ax, geometry, top_mm=None, title=""):
    g = geometry
    ax.set_aspect("equal")
    ax.set_xlim(g.left_x_m * MM - g.lip_length_m * MM - 1, g.right_x_m * MM + g.lip_length_m * MM + 5)
    ax.set_ylim(-1, (top_mm if top_mm is not None else g.height_m * MM) + 1)
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.grid(False)
    ax.set_title(title)


def bed_figure(geometry, top_mm, cols=1, width_in=12.0):
    """A figure of `cols` bed panels side by side, as tall as the panels' aspect needs (equal
    axes would otherwise leave bands of white above and below)."""
    span_x = geometry.width_m * MM + 2 * geometry.lip_length_m * MM + 6
    panel = width_in / cols
    height = max(3.0, panel * (top_mm + 2) / span_x + 1.3)
    return style.new_figure(width_in, height, 1, cols)


def bed_top_mm(grains):
    return float(np.max(grains["y_m"] + grains["radius_m"]) * MM)


def layer_colours(grains):
    layers = grains["layer"].astype(int) if "layer" in grains else np.zeros(len(grains["x_m"]), int)
    palette = np.array(style.LAYER_COLOURS)
    return palette[layers % len(palette)]


def failure_snapshots(run):
    """Snapshots just before and just after the critical failure: the last one at or before f,
    and the one nearest the bottom of the drop (where the failure has happened)."""
    f = claims.failure_mm(run)
    trough = claims.failure_trough_mm(run)
    before = snapshots.nearest(run, f, before_mm=f + claims.EDGE_MM)
    after = snapshots.nearest(run, trough, after_mm=f + claims.EDGE_MM)
    return f, before, after


# --- Fig. 3 ------------------------------------------------------------------------------------
def fig3(run):
    """The bed before consolidation and at 0, 2 and 4 mm, grains coloured by initial layer."""
    wanted = [("(a) before consolidation", snapshots.initial(run)),
              ("(b) shear displacement", snapshots.nearest(run, 0.0)),
              ("(c) shear displacement", snapshots.nearest(run, 2.0)),
              ("(d) shear displacement", snapshots.last(run))]
    fig, axes = style.new_figure(11, 8.5, 2, 2)
    top = None
    for k, (title, index) in enumerate(wanted):
        ax = axes.flat[k]
        if index is None or run.grains(index) is None:
            ax.set_axis_off()
            continue
        grains = run.grains(index)
        s = snapshots.displacement_of(run, index) if k else 0.0
        draw_disks(ax, grains, layer_colours(grains))
        draw_box(ax, run.geometry, s)
        if k == 0:
            frame(ax, run.geometry, title=title)
        else:
            # The sheared bed's panels share one height: the settled bed plus a margin.
            top = top or bed_top_mm(grains) + 6
            frame(ax, run.geometry, top, "%s %.2f mm" % (title, s))
    fig.suptitle("Fig. 3: snapshots, grains coloured by their initial layer")
    return fig


# --- Fig. 4 ------------------------------------------------------------------------------------
def upper_speeds(run, grains):
    """Speeds and centres (mm) of the upper box's grains: above the shear plane, between its
    walls (the probes' fast-grain sample, docs/outputs.md)."""
    g = run.geometry
    upper = ((grains["y_m"] > g.shear_plane_y_m) & (grains["x_m"] > g.left_x_m)
             & (grains["x_m"] < g.left_x_m + g.width_m))
    speed = np.hypot(grains["vx_m_per_s"][upper], grains["vy_m_per_s"][upper])
    return speed, grains["x_m"][upper] * MM, grains["y_m"][upper] * MM


def burst_snapshot(run):
    """The snapshot of the drop after f, (f, trough], whose upper-box grains move fastest (the
    largest 95th-percentile speed): the failure as it happens. f itself is the peak before the
    drop, when the bed is still quiet (the dense snapshots are 0.01 mm apart, the burst lasts a
    few of them). Falls back to the snapshot nearest f when none lies in the drop."""
    f = claims.failure_mm(run)
    trough = claims.failure_trough_mm(run)
    d = run.snapshots["shear_displacement_mm"]
    best, best_p95 = None, -1.0
    for k in np.flatnonzero((d > f + claims.EDGE_MM) & (d <= trough + claims.EDGE_MM)):
        index = int(run.snapshots["index"][k])
        grains = run.grains(index)
        if grains is None:
            continue
        speed = upper_speeds(run, grains)[0]
        p95 = float(np.percentile(speed, 95)) if len(speed) else 0.0
        if p95 > best_p95:
            best, best_p95 = index, p95
    return best if best is not None else snapshots.nearest(run, f)


def fastest_centroid(run, grains):
    """The centroid (mm) of the fastest 5 % of the upper box's grains."""
    speed, x, y = upper_speeds(run, grains)
    if not len(speed):
        return run.geometry.left_x_m * MM, run.geometry.shear_plane_y_m * MM
    top = np.argsort(speed)[-max(1, len(speed) // 20):]
    return float(np.mean(x[top])), float(np.mean(y[top]))


def fig4(run):
    """Grain velocity vectors at the fastest moment of the critical failure, whole bed and close
    to its fastest grains."""
    f = claims.failure_mm(run)
    index = burst_snapshot(run)
    grains = run.grains(index)
    s = snapshots.displacement_of(run, index)
    fig, axes = style.new_figure(12, 5, 1, 2, gridspec_kw={"width_ratios": [3, 2]})
    centre = fastest_centroid(run, grains)
    speed = np.hypot(grains["vx_m_per_s"], grains["vy_m_per_s"])
    g = run.geometry
    for k, ax in enumerate(axes.flat):
        draw_disks(ax, grains, style.DISK_GREY, alpha=0.6)
        draw_box(ax, g, s)
        arrows = ax.quiver(grains["x_m"] * MM, grains["y_m"] * MM, grains["vx_m_per_s"] * MM,
                           grains["vy_m_per_s"] * MM, speed * MM, cmap="viridis", angles="xy",
                           scale_units="xy", scale=_arrow_scale(speed, g.diameter_m),
                           width=0.002 if k == 0 else 0.004)
        frame(ax, g, bed_top_mm(grains) + 4)
        if k == 1:
            # 24 mm across, kept inside the box (the lower box may have moved right by s).
            left, right = g.left_x_m * MM - 1, (g.left_x_m + g.width_m) * MM + s + 1
            x0 = min(max(centre[0] - 12, left), max(right - 24, left))
            ax.set_xlim(x0, x0 + 24)
            ax.set_ylim(max(centre[1] - 10, -1), centre[1] + 10)
            ax.set_title("(b) around the fastest 5 %% of the upper box, (%.1f, %.1f) mm" % centre)
        else:
            ax.plot(*centre, marker="o", mfc="none", mec="red", ms=18, mew=1.5)
            ax.set_title("(a) whole bed at %.3f mm, the fastest moment of the drop after f = %.3f mm"
                         % (s, f), fontsize="medium")
    fig.colorbar(arrows, ax=axes.flat[1], label="grain speed (mm/s)")
    fig.suptitle("Fig. 4: velocity distribution during the critical failure (arrows: the 99th "
                 "percentile speed, %.2g mm/s, is 3 grain diameters long)"
                 % (float(np.percentile(speed, 99)) * MM if len(speed) else 0.0))
    return fig


def _arrow_scale(speed, diameter_m):
    """Arrow length: the 99th-percentile speed draws as 3 diameters."""
    top = float(np.percentile(speed, 99)) if len(speed) else 0.0
    return (top * MM) / (3 * diameter_m * MM) if top > 0 else 1.0


# --- Figs 5 and 6 ------------------------------------------------------------------------------
def contact_segments(grains, contacts):
    """Segments between the centres of touching grains (to the contact point for a wall), in mm,
    the contacts' force magnitudes, N/m, and which contacts they are (indices into `contacts`:
    those whose grains are all in the snapshot)."""
    position = {int(i): (x, y) for i, x, y in zip(grains["id"], grains["x_m"], grains["y_m"])}
    segments, forces, drawn = [], [], []
    kinds = contacts.get("kind", np.array(["grain"] * len(contacts["i"]), dtype=object))
    magnitude = np.hypot(contacts["fx_N_per_m"], contacts["fy_N_per_m"])
    for k, (kind, i, j, px, py, force) in enumerate(zip(kinds, contacts["i"], contacts["j"],
                                                        contacts["x_m"], contacts["y_m"], magnitude)):
        a = position.get(int(i))
        if a is None:
            continue
        b = position.get(int(j)) if str(kind) == "grain" else (px, py)
        if b is None:
            continue
        segments.append([(a[0] * MM, a[1] * MM), (b[0] * MM, b[1] * MM)])
        forces.append(force)
        drawn.append(k)
    return segments, np.array(forces), drawn


def fig5(run):
    """Contact forces just before the critical failure: lines between centres, width ~ force."""
    f, before, _ = failure_snapshots(run)
    grains, contacts = run.grains(before), run.contacts(before)
    s = snapshots.displacement_of(run, before)
    fig, axes = bed_figure(run.geometry, bed_top_mm(grains) + 4, 1, 10)
    ax = axes[0, 0]
    draw_disks(ax, grains, style.DISK_GREY, alpha=0.35)
    segments, forces, _ = contact_segments(grains, contacts)
    top = float(forces.max()) if len(forces) else 1.0
    ax.add_collection(LineCollection(segments, linewidths=0.2 + 3.0 * forces / top,
                                     colors="#1a1a1a"))
    draw_box(ax, run.geometry, s)
    frame(ax, run.geometry, bed_top_mm(grains) + 4,
          "at %.3f mm (f = %.3f mm); line width proportional to |F|, widest = %.3g N/m"
          % (s, f, top))
    fig.suptitle("Fig. 5: contact force distribution before the critical failure")
    return fig


def contact_keys(contacts):
    """Each contact's identity: its kind, and its grain and the other grain or wall (two grains
    in the order of their ids: a snapshot names a pair's grains in the engine's order, which the
    neighbour lists' rebuilds change)."""
    kinds = contacts.get("kind", np.array(["grain"] * len(contacts["i"]), dtype=object))
    keys = []
    for kind, i, j in zip(kinds, contacts["i"], contacts["j"]):
        i, j = int(i), int(j)
        keys.append((str(kind), min(i, j), max(i, j)) if str(kind) == "grain" else (str(kind), i, j))
    return keys


def fig6(run):
    """The contact network just before and just after the critical failure, with the contacts
    that opened in between (red, in (a)) and those that formed (blue, in (b)): the paper reads
    the failure as the network cut near a side wall."""
    f, before, after = failure_snapshots(run)
    keys = {index: set(contact_keys(run.contacts(index))) for index in (before, after)
            if index is not None}
    fig, axes = bed_figure(run.geometry, bed_top_mm(run.grains(before)) + 4, 2)
    panels = ((axes[0, 0], before, after, "(a) before", "opened by (b)", "#c0392b"),
              (axes[0, 1], after, before, "(b) after", "formed since (a)", "#2471a3"))
    for ax, index, other, name, change, colour in panels:
        if index is None:
            ax.set_axis_off()
            continue
        grains, contacts = run.grains(index), run.contacts(index)
        s = snapshots.displacement_of(run, index)
        segments, _, drawn = contact_segments(grains, contacts)
        every = contact_keys(contacts)
        ids = [every[k] for k in drawn]
        changed = np.array([other is not None and key not in keys[other] for key in ids], bool)
        grain_count = sum(1 for key in ids if key[0] == "grain")
        ax.add_collection(LineCollection([seg for seg, c in zip(segments, changed) if not c],
                                         linewidths=0.4, colors="#1a1a1a"))
        ax.add_collection(LineCollection([seg for seg, c in zip(segments, changed) if c],
                                         linewidths=1.2, colors=colour))
        draw_box(ax, run.geometry, s)
        frame(ax, run.geometry, bed_top_mm(grains) + 4,
              "%s: %.3f mm, %d grain and %d wall contacts;\n%d %s (%s)"
              % (name, s, grain_count, len(ids) - grain_count, int(changed.sum()), change,
                 "red" if colour == "#c0392b" else "blue"))
    fig.suptitle("Fig. 6: contact network around the critical failure (f = %.3f mm)" % f)
    return fig


def surface_profiles(run):
    """Free surface at 0, 2 and 4 mm (the change Figs 3b-d show), relative to the shear plane."""
    fig, axes = style.new_figure(8, 4)
    ax = axes[0, 0]
    for target, colour in ((0.0, "#1b4f72"), (2.0, "#2e86c1"), (None, "#c0392b")):
        index = snapshots.nearest(run, target) if target is not None else snapshots.last(run)
        surface = run.surface(index) if index is not None else None
        if surface is None:
            continue
        order = np.argsort(surface["x_m"])
        ax.plot(surface["x_m"][order] * MM, surface["surface_y_m"][order] * MM, color=colour,
                marker=".", label="%.2f mm" % snapshots.displacement_of(run, index))
    g = run.geometry
    for x in (g.left_x_m, g.right_x_m):
        ax.axvline(x * MM, color=style.WALL_COLOUR, lw=1)
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("free surface y (mm)")
    ax.legend(title="shear displacement")
    ax.set_title("Free surface profiles (Figs 3b-d): falls at the left wall, rises at the right")
    return fig


def displacement_loci(run, max_paths=400):
    """Paths of upper-box grains over the shear snapshots, magnified, showing the convective
    (anti-clockwise) flow the paper describes."""
    order = snapshots.in_time_order(run)
    frames = [run.grains(index) for index in order]
    frames = [g for g in frames if g is not None]
    fig, axes = style.new_figure(12, 6)
    ax = axes[0, 0]
    if len(frames) < 2:
        ax.set_title("Displacement loci: fewer than two snapshots")
        return fig
    ids = frames[0]["id"].astype(np.int64)
    for g in frames[1:]:
        ids = np.intersect1d(ids, g["id"].astype(np.int64))
    paths = []
    for g in frames:
        rank = np.argsort(g["id"].astype(np.int64))
        at = rank[np.searchsorted(g["id"].astype(np.int64)[rank], ids)]
        paths.append(np.column_stack([g["x_m"][at], g["y_m"][at]]))
    paths = np.stack(paths, axis=1) * MM                      # grain, snapshot, xy
    upper = paths[:, 0, 1] > run.geometry.shear_plane_y_m * MM
    chosen = np.flatnonzero(upper)[::max(1, int(np.ceil(upper.sum() / max_paths)))]
    travel = np.linalg.norm(paths[chosen, -1] - paths[chosen, 0], axis=1)
    typical = float(np.percentile(travel, 90)) if len(travel) else 0.0
    gain = float(np.clip(np.round(2.0 * run.geometry.diameter_m * MM / typical), 1, 50)) if typical > 0 else 1.0
    start = paths[chosen, :1]
    drawn = start + gain * (paths[chosen] - start)
    ax.add_collection(LineCollection(list(drawn), colors="#2c3e50", linewidths=0.7))
    ax.plot(drawn[:, -1, 0], drawn[:, -1, 1], "o", ms=1.5, color="#c0392b")
    frame(ax, run.geometry, float(paths[:, :, 1].max()) + 4)
    ax.set_ylim(run.geometry.shear_plane_y_m * MM - 3, float(paths[:, :, 1].max()) + 3)
    draw_box(ax, run.geometry, snapshots.displacement_of(run, order[-1]))
    ax.set_title("Displacement loci of upper-box grains, 0 to %.2f mm, displacements x%g "
                 "(red dot: end)" % (snapshots.displacement_of(run, order[-1]), gain))
    return fig
