"""report.html: one self-contained file (figures embedded as base64 PNG) that opens from disk."""

import base64
import datetime
import html as escape_html
import os

import numpy as np

from . import claims as claim_tests

CSS = """
body { font-family: sans-serif; max-width: 1150px; margin: 1em auto; padding: 0 1em;
       color: #222; line-height: 1.4; }
h1 { font-size: 1.5em; } h2 { border-bottom: 1px solid #ccc; margin-top: 2em; }
table { border-collapse: collapse; margin: 0.5em 0; font-size: 0.9em; }
td, th { border: 1px solid #ccc; padding: 0.25em 0.5em; vertical-align: top; text-align: left; }
th { background: #f2f2f2; }
.holds { background: #d5f5e3; font-weight: bold; } .fails { background: #fadbd8; font-weight: bold; }
.numbers { font-family: monospace; font-size: 0.85em; white-space: pre-wrap; }
figure { margin: 1.5em 0; } figure img { max-width: 100%; border: 1px solid #eee; }
figcaption { font-size: 0.9em; color: #444; }
pre { background: #f8f8f8; padding: 0.5em; overflow-x: auto; font-size: 0.85em; }
.warning { color: #a04000; }
"""


def esc(text):
    return escape_html.escape(str(text))


def number(value):
    """A value for a table: floats to 4 significant digits, containers compactly."""
    if isinstance(value, bool) or value is None:
        return str(value).lower() if isinstance(value, bool) else "n/a"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return "%.4g" % value if np.isfinite(value) else str(value)
    if isinstance(value, dict):
        return "{" + ", ".join("%s: %s" % (k, number(v)) for k, v in value.items()) + "}"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(number(v) for v in value) + "]"
    return str(value)


def lines_of(mapping):
    """A dict as one 'key: value' per line (the numbers behind a verdict)."""
    if not isinstance(mapping, dict):
        return esc(number(mapping))
    return "\n".join(esc("%s: %s" % (k, number(v))) for k, v in mapping.items())


def table(rows, header=None):
    out = ["<table>"]
    if header:
        out.append("<tr>" + "".join("<th>%s</th>" % esc(h) for h in header) + "</tr>")
    for row in rows:
        out.append("<tr>" + "".join("<td>%s</td>" % cell for cell in row) + "</tr>")
    out.append("</table>")
    return "\n".join(out)


def verdict_cell(holds, text=None):
    css = "holds" if holds else "fails"
    return '<span class="%s">%s</span>' % (css, esc(text or ("holds" if holds else "does not hold")))


# --- sections ----------------------------------------------------------------------------------
def inputs_section(runset):
    run = runset.first
    s = run.summary
    g = run.geometry
    rows = [(esc(k), esc(number(s.get(k)))) for k in ("config", "grains", "dt_s", "steps") if k in s]
    for name in ("diameter_m", "shear_plane_y_m", "width_m", "height_m", "left_x_m"):
        source = g.source[name]
        note = "" if source != "default" else ' <span class="warning">(not in summary.json: default)</span>'
        rows.append((esc(name), "%s <small>from %s</small>%s" % (esc(number(getattr(g, name))),
                                                                 esc(source), note)))
    parts = ["<h2>Inputs</h2>", "<p>Run folder: <code>%s</code>%s</p>"
             % (esc(runset.path), " (ensemble of %d seeds; the bed figures show seed 1)"
                % len(runset.runs) if runset.is_ensemble else ""), table(rows, ["input", "value"])]
    if run.config_text:
        parts.append("<details><summary>config.toml as run</summary><pre>%s</pre></details>"
                     % esc(run.config_text))
    return "\n".join(parts)


def flatten(mapping, prefix=""):
    """summary.json as (dotted key, value) pairs, lists of walls left out."""
    for key, value in mapping.items():
        name = prefix + key
        if isinstance(value, dict):
            yield from flatten(value, name + ".")
        elif not isinstance(value, list):
            yield name, value


def run_numbers(run):
    """The run's own numbers: everything in summary.json, and a few from the time series."""
    pairs = list(flatten(run.summary))
    d = run.shear("shear_displacement_mm")
    if len(d):
        pairs.append(("timeseries: shear rows", len(d)))
        pairs.append(("timeseries: final shear displacement (mm)", float(d[-1])))
        for column in ("shear_force_N_per_m", "contact_force_sum_upper_N_per_m",
                       "contact_force_sum_lower_N_per_m"):
            if run.has(column):
                values = run.shear(column)
                pairs.append(("timeseries: %s mean / max" % column,
                              "%s / %s" % (number(float(np.mean(values))),
                                           number(float(np.max(values))))))
        for column in ("inertial_number", "porosity_upper", "porosity_upper_moving"):
            if run.has(column):
                pairs.append(("timeseries: %s (median over shear)" % column,
                              float(np.nanmedian(run.shear(column)))))
        if run.has("energy_residual_J_per_m") and run.has("energy_wall_work_J_per_m"):
            pairs.append(("timeseries: energy closing error at the end (J/m)",
                          float(run.series["energy_residual_J_per_m"][-1])))
    return pairs


def numbers_section(runset, compare_sets):
    parts = ["<h2>The run's numbers</h2>"]
    for rs in [runset] + list(compare_sets):
        for k, run in enumerate(rs.runs):
            title = rs.label() if len(rs.runs) == 1 else "%s: %s" % (rs.label(), run.name)
            rows = [(esc(key), esc(number(value))) for key, value in run_numbers(run)]
            body = table(rows, ["quantity", "value"])
            if k == 0 and rs is runset:
                parts.append("<h3>%s</h3>%s" % (esc(title), body))
            else:
                parts.append("<details><summary>%s</summary>%s</details>" % (esc(title), body))
    return "\n".join(parts)


def claims_section(runset, compare_sets, combined):
    header = ["#", "claim (DESIGN.md section 4)", "verdict", "the numbers behind it", "test"]
    for other in compare_sets:
        header.append(other.label())
    rows = []
    for entry in combined:
        if runset.is_ensemble:
            verdict = verdict_cell(entry["holds"], "holds in %d of %d seeds"
                                   % (entry["holds_in_seeds"], entry["seeds"]))
            per_seed = entry["measured"]["per_seed"]
            numbers = "\n\n".join("seed %d (%s):\n%s" % (k + 1, "holds" if h else "fails",
                                                         lines_of(_short(m)))
                                  for k, (m, h) in enumerate(zip(per_seed, entry["holds_per_seed"])))
            if entry["id"] == 5:
                numbers = lines_of(entry["measured"]["slope_signs"]) + "\n\n" + numbers
        else:
            verdict = verdict_cell(entry["holds"])
            numbers = lines_of(_short(entry["measured"]))
        if entry.get("note"):
            numbers += "\n<em>%s</em>" % esc(entry["note"])
        row = [str(entry["id"]), esc(entry["claim"]), verdict,
               '<div class="numbers">%s</div>' % numbers,
               '<div class="numbers">%s</div>' % lines_of(entry["threshold"])]
        for other in compare_sets:
            c = entry["compare"][other.label()]
            text = "holds in %d of %d seeds" % (c["holds_in_seeds"], c["seeds"]) \
                if c["seeds"] > 1 else None
            cell = verdict_cell(c["holds"], text)
            if c.get("measured"):
                cell += '<div class="numbers">%s</div>' % lines_of(_short(c["measured"]))
            row.append(cell)
        rows.append(row)
    if runset.is_ensemble:
        f_text = ("f = %s mm, the mean over the seeds; each seed's claims use its own f. A claim's "
                  "verdict is 'holds' in a majority of seeds." % number(runset.mean_failure_mm()))
    else:
        f_text = "f = %s mm." % number(claim_tests.failure_mm(runset.first))
    intro = ("<p>Each claim of the paper is decided by the test DESIGN.md section 4 writes for it "
             "(docs/report.md says how each is implemented). %s</p>" % f_text)
    return "<h2>The paper's claims</h2>\n" + intro + table(rows, header)


def _short(measured):
    """Claim 3's list of bursts is long: show it as one line per burst."""
    if not isinstance(measured, dict) or "burst_list" not in measured:
        return measured
    out = {k: v for k, v in measured.items() if k != "burst_list"}
    for k, burst in enumerate(measured["burst_list"], start=1):
        out["burst %d" % k] = "peak at %.3f mm, x = %.2f mm, p95 = %.3g m/s, wall: %s" % (
            burst["peak_mm"], burst["x_m"] * 1e3, burst["p95_m_per_s"], burst["wall"])
    return out


def figure_block(name, title, caption, png_path, error):
    if error:
        return ('<figure><h3>%s</h3><p class="warning">not drawn: %s</p></figure>'
                % (esc(title), esc(error)))
    with open(png_path, "rb") as handle:
        data = base64.b64encode(handle.read()).decode("ascii")
    return ('<figure id="%s"><h3>%s</h3><img alt="%s" src="data:image/png;base64,%s">'
            '<figcaption>%s <a href="figures/%s.svg">SVG for print</a></figcaption></figure>'
            % (esc(name), esc(title), esc(title), data, esc(caption), esc(name)))


def write(path, runset, compare_sets, combined, figures):
    """figures: list of (name, title, caption, png path or None, error or None)."""
    compared = "".join("<li>%s: <code>%s</code></li>" % (esc(o.label()), esc(o.path))
                       for o in compare_sets)
    body = [
        "<h1>shearbox report: %s</h1>" % esc(runset.label()),
        "<p>Generated %s from <code>%s</code>. Reproduces the figures and tests the claims of "
        "\"Analysis of the shear behaviour of a grain assembly using DEM simulation\".</p>"
        % (esc(datetime.datetime.now().strftime("%Y-%m-%d %H:%M")), esc(runset.path)),
        ("<p>Compared with:</p><ul>%s</ul>" % compared) if compare_sets else "",
        claims_section(runset, compare_sets, combined),
        inputs_section(runset),
        numbers_section(runset, compare_sets),
        "<h2>Figures</h2>",
        "\n".join(figure_block(*f) for f in figures),
    ]
    return write_page(path, "shearbox report: " + runset.name, body)


def write_page(path, title, body):
    """A self-contained HTML page (the figures are inlined) of the body's parts; returns path."""
    document = ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
                "<title>%s</title><style>%s</style></head><body>\n%s\n"
                "</body></html>\n" % (esc(title), CSS, "\n".join(body)))
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as handle:
        handle.write(document)
    return path

