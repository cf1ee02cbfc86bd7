"""A synthetic series of shear tests under normal load (`shearbox sweep`, docs/outputs.md) with a
known Coulomb line.

`write_sweep(path, ...)` writes path/sweep.json and one run folder per (stress level, seed): the
time series of synthetic.write_run (no snapshots) with the lid columns added, and summary.json
with `lid` and `shear_results` computed from that time series by the rule of docs/outputs.md.
The normal stress carried across the shear plane is the nominal one plus a weight term
(`weight_Pa`, the upper bed's weight less the walls' friction) plus a little scatter per run; the
peak and residual shear stresses are tan_phi x that stress (c = 0) with a relative scatter per
run. Fitted against the nominal stress, the same points give a cohesion of tan_phi x weight_Pa.
"""

import json
import os

import numpy as np

from . import synthetic

DEFAULTS = dict(
    levels_kPa=(0.5, 1.0, 2.0, 4.0),
    seeds=(1, 2, 3),
    tan_phi_peak=0.4,
    tan_phi_residual=0.32,
    weight_Pa=250.0,
    sigma_scatter_Pa=15.0,     # per run, on the plane-carried stress
    tau_scatter=0.03,          # relative, per run, on the peak and residual stresses
    series_noise=0.002,        # relative, row to row, on the shear stress curves
    peak_mm=1.2,
    shear_mm=4.0,
    self_weight=True,          # write ../paper (no lid, no shear_results) and name it
    self_weight_seeds=0,       # > 0: ../paper is an ensemble of seed_1 ... seed_N
    lid_mode="stress",         # "height": the lid holds its height, sigma rises by
    height_rise=0.3,           # this fraction over the peak and falls back for the residual
)

STIFFNESS_SCALE = 50.0


def _tau_curve(d, peak, residual, peak_mm):
    """Rises to the peak, holds it over [peak_mm - 0.15, peak_mm + 0.15] (so that the 0.1 mm
    bins there average to the peak itself), then softens to the residual."""
    top = peak_mm - 0.15
    rise = peak * np.sqrt(np.clip(d / top, 0.0, 1.0))
    soft = residual + (peak - residual) * np.exp(-np.clip(d - peak_mm - 0.15, 0.0, None) / 0.3)
    return np.where(d <= peak_mm, rise, soft)


def _dilatancy_m(d, nominal_Pa):
    """Lid displacement: a little compression, then dilation, less under a larger stress."""
    scale = 1.0 / np.sqrt(max(nominal_Pa, 1.0) / 1e3)
    return 1e-3 * (-0.01 * (1 - np.exp(-d / 0.1)) + 0.06 * scale * (1 - np.exp(-d / 1.0)))


def _read_series(path):
    with open(path) as handle:
        header = handle.readline().strip().split(",")
        rows = [line.rstrip("\n").split(",") for line in handle if line.strip()]
    return header, rows


def _write_series(path, header, rows):
    with open(path, "w") as handle:
        handle.write(",".join(header) + "\n")
        for row in rows:
            handle.write(",".join(row) + "\n")


def _shear_results(d, tau, lid_m, sigma_plane, inertial, columns):
    """docs/outputs.md's rule (as src/scenarios/shear_box/shear_results.cpp applies it), written
    independently of the package: peak = largest mean over the 0.1 mm bins (its rows' mean
    displacements), residual and sigma = means over the last quarter of the shear."""
    bins = np.ceil(d / 0.1 - 1e-9).astype(int)       # (0, 0.1], (0.1, 0.2], ...
    best = None
    for b in np.unique(bins):
        rows = bins == b
        value = tau[rows].mean()
        if best is None or value > best[0]:
            best = (value, d[rows].mean(), 1e3 * lid_m[rows].mean())
    lo = 0.75 * d[-1]                 # the shear starts at 0 mm
    window = d >= lo - 1e-9
    return {
        "peak": {"shear_stress_Pa": float(best[0]), "shear_displacement_mm": float(best[1]),
                 "lid_displacement_mm": float(best[2])},
        "residual": {"shear_stress_Pa": float(tau[window].mean()), "from_mm": float(lo),
                     "to_mm": float(d[-1]),
                     "shear_stress_wall_Pa": float(columns["shear_stress_wall_Pa"][window].mean()),
                     "shear_stress_upper_box_Pa":
                         float(columns["shear_stress_upper_box_Pa"][window].mean()),
                     "lid_stress_Pa": float(columns["lid_stress_Pa"][window].mean())},
        "normal_stress_plane_Pa": float(sigma_plane[window].mean()),
        "stress_measure": "shear_stress_plane_Pa",
        "inertial_number_max": float(inertial.max()),
    }


def write_lid_run(path, nominal_Pa, seed, p, lid=True, summary_results=True):
    """One run: synthetic.write_run's series with the lid columns; returns the run's truth."""
    synthetic.write_run(path, seed=seed, with_snapshots=False, shear_mm=p["shear_mm"])
    rng = np.random.default_rng(1000 + seed + int(nominal_Pa))
    header, rows = _read_series(os.path.join(path, "timeseries.csv"))
    stage = [r[header.index("stage")] for r in rows]
    shear = np.array([s == "shear" for s in stage])
    d_all = np.array([float(r[header.index("shear_displacement_mm")]) for r in rows])
    d = d_all[shear]
    n = len(d)
    with open(os.path.join(path, "summary.json")) as handle:
        summary = json.load(handle)
    width = summary["box"]["width_m"]
    sigma_plane = nominal_Pa + p["weight_Pa"] + rng.normal(0, p["sigma_scatter_Pa"])
    height = lid and p["lid_mode"] == "height"
    # Constant height: sigma follows the shear stress's shape, (1 + rise) x at the peak.
    rise = p["height_rise"] if height else 0.0
    peak = (p["tan_phi_peak"] * sigma_plane * (1 + rise)
            * (1 + rng.normal(0, p["tau_scatter"])))
    residual = p["tan_phi_residual"] * sigma_plane * (1 + rng.normal(0, p["tau_scatter"]))
    tau = _tau_curve(d, peak, residual, p["peak_mm"]) * (1 + rng.normal(0, p["series_noise"], n))
    shape = _tau_curve(d, 1.0, 0.0, p["peak_mm"])
    sigma_series = sigma_plane * (1 + rise * shape) * (1 + rng.normal(0, p["series_noise"], n))
    lid_m = _dilatancy_m(d, nominal_Pa) if lid else np.zeros(n)
    lid_stress = (nominal_Pa * (1 + rng.normal(0, p["series_noise"], n)) if lid else np.zeros(n))
    inertial = np.full(n, 1e-4) * (1 + 0.1 * rng.random(n))
    columns = {
        "lid_y_m": (0.025 + lid_m) if lid else np.zeros(n),
        "lid_displacement_m": lid_m,
        "lid_force_N_per_m": lid_stress * width,
        "lid_stress_Pa": lid_stress,
        "shear_stress_wall_Pa": 0.8 * tau,                 # the wall alone misses the lip's part
        "shear_stress_upper_box_Pa": 1.03 * tau,
        "shear_stress_plane_Pa": tau,
        "normal_stress_plane_Pa": sigma_series,
        "stress_xy_Pa": 0.9 * tau,
        "inertial_number": inertial,
    }
    # The force columns say the same as the stresses.
    columns["shear_force_N_per_m"] = columns["shear_stress_wall_Pa"] * width
    columns["balance_plane_fx_N_per_m"] = tau * width
    for name, values in columns.items():
        full = np.zeros(len(rows))
        full[shear] = values
        if name == "lid_y_m" and lid:
            full[~shear] = 0.025
        if name in header:
            k = header.index(name)
        else:
            header.append(name)
            k = len(header) - 1
            for r in rows:
                r.append("0")
        for r, v in zip(rows, full):
            r[k] = "%.17g" % v
    _write_series(os.path.join(path, "timeseries.csv"), header, rows)
    if lid:
        kn = 2e6
        summary["lid"] = {"mode": p["lid_mode"], "target_stress_Pa": nominal_Pa,
                          "stiffness_scale": STIFFNESS_SCALE,
                          "stiffness_number": kn / nominal_Pa, "dt_s": 1.4e-5,
                          "shear_speed_m_per_s": 0.005}
    if summary_results:
        summary["shear_results"] = _shear_results(d, tau, lid_m, sigma_series, inertial,
                                                  columns)
    with open(os.path.join(path, "summary.json"), "w") as handle:
        json.dump(summary, handle, indent=2)
    return {"sigma_plane_Pa": sigma_plane, "sigma_at_peak_Pa": sigma_plane * (1 + rise),
            "peak_Pa": peak, "residual_Pa": residual}


def write_sweep(path, **overrides):
    """path/sweep.json with its runs (and path/../paper, the self-weight case, unless
    self_weight=False); returns the parameters and the per-run truth."""
    unknown = set(overrides) - set(DEFAULTS)
    if unknown:
        raise TypeError("unknown synthetic sweep parameters: %s" % sorted(unknown))
    p = dict(DEFAULTS, **overrides)
    os.makedirs(path, exist_ok=True)
    runs, truth = [], []
    for level in p["levels_kPa"]:
        for seed in p["seeds"]:
            folder = "sigma_%gkPa/seed_%d" % (level, seed)
            truth.append(write_lid_run(os.path.join(path, folder), 1e3 * level, seed, p))
            runs.append({"normal_stress_kPa": level, "seed": seed, "dir": folder})
    spec = {"config": "synthetic_friction", "normal_stress_kPa": list(p["levels_kPa"]),
            "seeds": list(p["seeds"]), "runs": runs}
    if p["self_weight"]:
        paper = os.path.join(os.path.dirname(os.path.abspath(path)), "paper")
        if p["self_weight_seeds"]:
            for seed in range(1, p["self_weight_seeds"] + 1):
                write_lid_run(os.path.join(paper, "seed_%d" % seed), 0.0, seed, p, lid=False,
                              summary_results=False)
        else:
            write_lid_run(paper, 0.0, 1, p, lid=False, summary_results=False)
        spec["self_weight"] = "../paper"
    with open(os.path.join(path, "sweep.json"), "w") as handle:
        json.dump(spec, handle, indent=2)
    return p, truth
