"""One look for every figure, and saving each as PNG (to read) and SVG (to print)."""

import os
import sys
import traceback

import matplotlib

matplotlib.use("Agg")  # files only: the report must run on a machine without a display
import matplotlib.pyplot as plt  # noqa: E402

PNG_DPI = 110

# Curve colours by quantity, the same in every figure.
COLOURS = {
    "upper": "#c0392b",
    "lower": "#2471a3",
    "shear": "#111111",
    "contacts": "#7d3c98",
    "porosity": "#1e8449",
    "love_weber": "#d68910",
    "plane": "#5d6d7e",
}
# Line style by run set: the main run solid, the compared ones dashed, dotted, dash-dotted.
LINESTYLES = ["-", "--", ":", "-."]
# Grains by their initial layer: two alternating colours make the bands' deformation readable.
LAYER_COLOURS = ["#3b6ea8", "#e8c468"]
DISK_GREY = "#c8c8c8"
WALL_COLOUR = "#222222"

plt.rcParams.update({
    "figure.dpi": PNG_DPI,
    "font.size": 9,
    "axes.titlesize": 10,
    "axes.labelsize": 9,
    "legend.fontsize": 8,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "svg.fonttype": "none",  # text stays text in the SVG
})

DISPLACEMENT_LABEL = "shear displacement (mm)"


def linestyle(set_index):
    return LINESTYLES[set_index % len(LINESTYLES)]


def new_figure(width_in, height_in, rows=1, cols=1, **kwargs):
    fig, axes = plt.subplots(rows, cols, figsize=(width_in, height_in), squeeze=False,
                             layout="constrained", **kwargs)
    return fig, axes


def draw_each(figures, draw, folder):
    """Every figure of `figures` ((name, title, caption, function, ...) each), drawn by
    draw(function) and saved in folder; one that cannot be drawn (missing files) is reported
    beside the others, not fatal. Returns (name, title, caption, png or None, error or None)."""
    drawn = []
    for name, title, caption, function, *rest in figures:
        try:
            fig = draw(function, *rest)
            drawn.append((name, title, caption, save(fig, folder, name), None))
        except Exception as error:  # noqa: BLE001 - one broken figure must not lose the report
            traceback.print_exc(file=sys.stderr)
            drawn.append((name, title, caption, None, "%s: %s" % (type(error).__name__, error)))
            plt.close("all")
    return drawn


def save(fig, folder, name):
    """Write folder/name.png and folder/name.svg; returns the PNG's path."""
    os.makedirs(folder, exist_ok=True)
    png = os.path.join(folder, name + ".png")
    fig.savefig(png, dpi=PNG_DPI, bbox_inches="tight")
    fig.savefig(os.path.join(folder, name + ".svg"), bbox_inches="tight")
    plt.close(fig)
    return png
