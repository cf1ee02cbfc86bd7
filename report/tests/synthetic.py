"""A small but complete results folder in the format of docs/outputs.md, made up to order.

`write_run(path, **overrides)` writes config.toml, timeseries.csv, snapshots/ (index, grains,
contacts, surface) and summary.json for a toy bed (a hexagonal pack of ~500 disks in a 30 mm
box). Each of the seven claims of DESIGN.md section 4 has a parameter that makes it hold (the
defaults) or fail; DOCTORED gives, per claim, the overrides that contradict it.
"""

import json
import os

import numpy as np

RHO = 1607.0
G = 9.81

DEFAULTS = dict(
    seed=1,
    dt_s=1e-4,
    width_m=0.030,
    plane_y_m=0.008,
    height_m=0.030,
    diameter_m=0.001,
    bed_rows=16,
    layer_thickness_m=0.002,
    shear_mm=4.0,
    row_mm=0.01,                      # one time-series row per 0.01 mm of shear (10 ms)
    consolidation_rows=50,
    failure_mm=2.37,
    # claim 1: how far the free surface follows the bed's rotation (1: as the grains do)
    surface_factor=1.0,
    # claim 2: rotation rate of the upper bed per 1 mm window, rad per mm (> 0: anti-clockwise)
    omega_per_mm=(0.02, 0.02, 0.02, 0.02),
    # claim 3: velocity bursts as (shear displacement mm, x of the fastest grains as a fraction
    # of the width)
    bursts=((0.8, 0.08), (1.6, 0.93), (2.37, 0.05), (3.1, 0.95), (3.6, 0.5)),
    # claim 4: the upper sum's slope before f (N/m per mm), the lower one's, the drop at f
    upper_slope=2.0,
    lower_slope=-1.5,
    drop_fraction=0.2,
    # claim 5: slopes over [f - 0.87, f] of the upper contact count and porosity (per mm)
    contacts_slope=-20.0,
    porosity_slope=0.01,
    upper_window_slope=None,          # None: same as upper_slope
    # claim 6: does the shear force follow the upper sum?
    shear_force_follows=True,
    # claim 7: net downward crossings per mm before and after f
    crossing_before=10.0,
    crossing_after=60.0,
    with_snapshots=True,
    snapshot_step_mm=0.1,             # the regular snapshots (docs/outputs.md: every 0.1 mm)
    dense_failure=True,               # the `failure` snapshots every 0.01 mm around f
)

DOCTORED = {
    1: dict(surface_factor=0.2),
    2: dict(omega_per_mm=(0.02, 0.02, -0.01, 0.02)),
    3: dict(bursts=((0.8, 0.08), (1.6, 0.5), (2.37, 0.05), (3.1, 0.45), (3.6, 0.5))),
    4: dict(drop_fraction=0.05),
    5: dict(contacts_slope=+20.0),
    6: dict(shear_force_follows=False),
    7: dict(crossing_before=60.0, crossing_after=10.0),
}

WALLS = ["lower_floor", "lower_left", "lower_right", "lower_lip",
         "upper_left", "upper_right", "upper_lip"]


def _ar1(rng, n, sigma, rho=0.5):
    """Autocorrelated noise: the fluctuations of a real run are not independent row to row."""
    e = rng.normal(0.0, sigma * np.sqrt(1 - rho * rho), n)
    out = np.empty(n)
    out[0] = rng.normal(0.0, sigma)
    for k in range(1, n):
        out[k] = rho * out[k - 1] + e[k]
    return out


def _rotation(p, s_mm):
    """Cumulative rotation of the upper bed after s_mm of shear (rad), piecewise per 1 mm."""
    total = 0.0
    for k, omega in enumerate(p["omega_per_mm"]):
        total += omega * float(np.clip(s_mm - k, 0.0, 1.0))
    return total


# --- the bed --------------------------------------------------------------------------------------
def _lattice(p):
    d = p["diameter_m"]
    r = d / 2
    xs, ys = [], []
    for j in range(p["bed_rows"]):
        y = r + j * d * np.sqrt(3) / 2
        x = r + (j % 2) * r
        while x + r <= p["width_m"] + 1e-12:
            xs.append(x)
            ys.append(y)
            x += d
    return np.array(xs), np.array(ys)


def _positions(p, x0, y0, s_mm, rng):
    """Grain centres after s_mm of shear: the lower bed rides with the box, the upper bed turns
    anti-clockwise about a centre near its free surface, plus a little jitter."""
    x, y = x0.copy(), y0.copy()
    lower = y0 < p["plane_y_m"]
    x[lower] += s_mm * 1e-3
    xc, yc = p["width_m"] / 2, y0.max()
    angle = _rotation(p, s_mm)
    upper = ~lower
    x[upper] += -angle * (y0[upper] - yc)
    y[upper] += angle * (x0[upper] - xc)
    jitter = 0.02e-3 if s_mm > 0 else 0.0
    return x + rng.normal(0, jitter, len(x)), y + rng.normal(0, jitter, len(y))


def _velocities(p, x0, y0, s_mm):
    """Velocity field of the model at s_mm (the box moves at 1 mm/s), with a collapse near the
    left wall around the critical failure."""
    v = 1e-3
    vx, vy = np.zeros_like(x0), np.zeros_like(y0)
    lower = y0 < p["plane_y_m"]
    vx[lower] = v
    k = min(int(s_mm), len(p["omega_per_mm"]) - 1)
    omega = p["omega_per_mm"][k] * v / 1e-3            # rad per s
    xc, yc = p["width_m"] / 2, y0.max()
    vx[~lower] = -omega * (y0[~lower] - yc)
    vy[~lower] = omega * (x0[~lower] - xc)
    if abs(s_mm - p["failure_mm"]) <= 0.03:
        near = (x0 < 6e-3) & (y0 > p["plane_y_m"]) & (y0 < p["plane_y_m"] + 5e-3)
        vx[near] += 0.01
        vy[near] -= 0.01
    return vx, vy


def _contacts(p, x, y, rng):
    """Grain pairs closer than 1.05 d, and grains touching the floor."""
    d = p["diameter_m"]
    dx = x[None, :] - x[:, None]
    dy = y[None, :] - y[:, None]
    dist = np.hypot(dx, dy)
    i, j = np.nonzero(np.triu(dist < 1.05 * d, 1))
    nx, ny = dx[i, j] / dist[i, j], dy[i, j] / dist[i, j]
    depth = y.max() - 0.5 * (y[i] + y[j])
    weight = RHO * np.pi * (d / 2) ** 2 * G
    fn = weight * (1.0 + depth / d) * rng.uniform(0.5, 1.5, len(i))
    ft = fn * rng.uniform(-0.3, 0.3, len(i))
    rows = []
    for k in range(len(i)):
        fx = -(fn[k] * nx[k] - ft[k] * ny[k])
        fy = -(fn[k] * ny[k] + ft[k] * nx[k])
        rows.append(("grain", i[k], j[k], 0.5 * (x[i[k]] + x[j[k]]), 0.5 * (y[i[k]] + y[j[k]]),
                     nx[k], ny[k], fn[k], ft[k], fx, fy))
    floor = np.flatnonzero(y < 0.6 * d)
    for k in floor:
        f = weight * (1.0 + (y.max() - y[k]) / d)
        rows.append(("wall", k, 0, x[k], 0.0, 0.0, -1.0, f, 0.0, 0.0, f))
    return rows


def _surface(p, s_mm, x0, y0):
    """Free surface per one-diameter column: the top of the pack, tilted as the bed turns."""
    d = p["diameter_m"]
    columns = int(round(p["width_m"] / d))
    xs = (np.arange(columns) + 0.5) * d
    top = y0.max() + d / 2
    angle = _rotation(p, s_mm) * p["surface_factor"]
    return xs, top + angle * (xs - p["width_m"] / 2)


# --- the time series -----------------------------------------------------------------------------
def _series(p, rng, bed_height_m):
    n_cons, row = p["consolidation_rows"], p["row_mm"]
    n_shear = int(round(p["shear_mm"] / row))
    d = np.round(np.arange(1, n_shear + 1) * row, 10)
    f = p["failure_mm"]
    before = d <= f + 1e-9
    fall = (d > f + 1e-9) & (d <= f + 0.03 + 1e-9)
    # Upper contact-force sum: rising to f, a drop of drop_fraction within 0.03 mm, then flat.
    u_peak = 20.0 + p["upper_slope"] * f
    upper = np.where(before, 20.0 + p["upper_slope"] * d, u_peak * (1 - p["drop_fraction"]))
    upper[fall] = u_peak * (1 - p["drop_fraction"] * (d[fall] - f) / 0.03)
    window = (d >= f - 0.87) & before
    if p["upper_window_slope"] is not None:
        upper[window] = upper[window][0] + p["upper_window_slope"] * (d[window] - d[window][0])
    upper = upper + _ar1(rng, n_shear, 0.2)
    upper[np.argmin(np.abs(d - f))] += 0.5            # the peak just before the failure
    lower = np.where(before, 30.0 + p["lower_slope"] * d,
                     30.0 + p["lower_slope"] * f + 2.0 * (d - f)) + _ar1(rng, n_shear, 0.2)
    contacts = 400.0 + np.where(window, p["contacts_slope"] * (d - (f - 0.87)), 0.0)
    contacts = np.where(d > f, 400.0 + 5.0, contacts)
    contacts = np.round(contacts + rng.normal(0, 2, n_shear))
    porosity = 0.18 + np.where(window, p["porosity_slope"] * (d - (f - 0.87)), 0.0)
    porosity = porosity + rng.normal(0, 5e-4, n_shear)
    if p["shear_force_follows"]:
        shear = 0.1 * upper + rng.normal(0, 0.02, n_shear)
    else:
        shear = 2.0 - 0.2 * d + 0.3 * np.sin(9 * d) + rng.normal(0, 0.05, n_shear)
    p95 = 2e-3 * np.exp(rng.normal(0, 0.2, n_shear))
    cx = rng.uniform(0.3, 0.7, n_shear) * p["width_m"]
    for at_mm, x_fraction in p["bursts"]:
        k = int(np.argmin(np.abs(d - at_mm)))
        p95[k:k + 3] = [3e-2, 6e-2, 4e-2][:len(p95[k:k + 3])]
        cx[k:k + 3] = x_fraction * p["width_m"]
    rate = np.where(d <= f, p["crossing_before"], np.where(d <= f + 0.5, p["crossing_after"], 5.0))
    up = rng.poisson(2.0 * row, n_shear)
    down = up + rng.poisson(rate * row)
    # Rows of the consolidation stage: the bed settles, nothing is sheared.
    cols = {}
    t = np.concatenate([np.linspace(1.0 / n_cons, 1.0, n_cons), 1.0 + d])  # 1 mm/s
    stage = ["consolidation"] * n_cons + ["shear"] * n_shear
    settle = np.exp(-np.linspace(0, 6, n_cons))

    def both(cons, sh):
        return np.concatenate([np.asarray(cons, dtype=float) * np.ones(n_cons), sh])

    cols["time_s"] = t
    cols["stage"] = stage
    cols["shear_displacement_mm"] = both(0.0, d)
    cols["shear_force_N_per_m"] = both(0.1 * 20.0 * (1 - settle), shear)
    cols["contact_force_sum_upper_N_per_m"] = both(20.0 * (1 - settle), upper)
    cols["contact_force_sum_lower_N_per_m"] = both(30.0 * (1 - settle), lower)
    cols["contacts_upper"] = both(400.0 * (1 - settle), contacts)
    cols["contacts_lower"] = both(600.0 * (1 - settle), np.round(600 + rng.normal(0, 2, n_shear)))
    for name in WALLS:
        fx = shear if name == "upper_right" else 0.05 * rng.normal(0, 1, n_shear)
        cols["wall_%s_fx_N_per_m" % name] = both(0.0, fx)
        cols["wall_%s_fy_N_per_m" % name] = both(0.0, np.full(n_shear, 5.0 if name == "lower_floor" else 0.0))
        cols["wall_%s_contacts" % name] = both(0.0, np.full(n_shear, 30.0 if name == "lower_floor" else 10.0))
    cols["porosity_upper"] = both(0.18, porosity)
    cols["porosity_upper_moving"] = both(0.18, porosity + 0.002)
    cols["porosity_lower"] = both(0.17, 0.17 + rng.normal(0, 5e-4, n_shear))
    kinetic = 1e-7 * (1 + p95 / 2e-3)
    cols["kinetic_energy_J_per_m"] = both(1e-3 * settle, kinetic)
    plane = shear + 0.1 * rng.normal(0, 1, n_shear)
    cols["balance_plane_fx_N_per_m"] = both(0.0, plane)
    cols["balance_left_wall_fx_N_per_m"] = both(0.0, 0.05 * rng.normal(0, 1, n_shear))
    cols["balance_right_wall_fx_N_per_m"] = both(0.0, -shear)
    cols["balance_lips_fx_N_per_m"] = both(0.0, np.zeros(n_shear))
    cols["balance_flux_fx_N_per_m"] = both(0.0, np.zeros(n_shear))
    rate_fx = plane + cols["balance_left_wall_fx_N_per_m"][n_cons:] - shear
    cols["balance_momentum_rate_fx_N_per_m"] = both(0.0, rate_fx + rng.normal(0, 1e-3, n_shear))
    cols["balance_residual_fx_N_per_m"] = both(0.0, rng.normal(0, 1e-3, n_shear))
    cols["stress_xx_Pa"] = both(0.0, 0.8 * shear / bed_height_m + rng.normal(0, 2, n_shear))
    cols["stress_xy_Pa"] = both(0.0, 0.3 * shear / bed_height_m)
    cols["stress_yx_Pa"] = cols["stress_xy_Pa"].copy()
    cols["stress_yy_Pa"] = both(0.0, np.full(n_shear, RHO * G * bed_height_m / 2))
    cols["fabric_xx"] = both(0.5, np.full(n_shear, 0.5))
    cols["fabric_xy"] = both(0.0, np.full(n_shear, 0.01))
    cols["fabric_yy"] = both(0.5, np.full(n_shear, 0.5))
    work = 2e-4 * d
    gravity = 1e-5 * d
    elastic = 1e-6 * (1 + 0.1 * np.sin(5 * d))
    cols["energy_kinetic_J_per_m"] = both(0.0, kinetic)
    cons_gravity = -1e-3 * (1 - settle)
    cols["energy_gravitational_J_per_m"] = both(cons_gravity, cons_gravity[-1] + gravity)
    cols["energy_elastic_J_per_m"] = both(1e-6 * (1 - settle), elastic)
    cons_diss = 1e-3 * (1 - settle)
    cols["energy_wall_work_J_per_m"] = both(0.0, work)
    cols["energy_dissipated_normal_J_per_m"] = both(0.6 * cons_diss, 0.6 * cons_diss[-1] + 0.3 * work)
    cols["energy_dissipated_tangential_J_per_m"] = both(0.3 * cons_diss, 0.3 * cons_diss[-1] + 0.2 * work)
    cols["energy_dissipated_slip_J_per_m"] = both(0.1 * cons_diss, 0.1 * cons_diss[-1] + 0.4 * work)
    cols["energy_lost_at_opening_J_per_m"] = both(0.0, 0.02 * work)
    cols["energy_residual_J_per_m"] = both(0.0, 0.08 * work - gravity - (elastic - 1e-6) - kinetic)
    cols["inertial_number"] = both(0.0, np.full(n_shear, 1e-4))
    cols["shear_zone_width_m"] = both(0.0, np.full(n_shear, 5e-3))
    cols["fast_speed_p95_m_per_s"] = both(0.05, p95)
    cols["fast_centroid_x_m"] = both(p["width_m"] / 2, cx)
    cols["fast_centroid_y_m"] = both(0.01, np.full(n_shear, p["plane_y_m"] + 2e-3))
    cols["crossed_down"] = both(0.0, down)
    cols["crossed_up"] = both(0.0, up)
    return cols


def _write_csv(path, header, rows):
    with open(path, "w") as handle:
        handle.write(",".join(header) + "\n")
        for row in rows:
            handle.write(",".join(v if isinstance(v, str) else "%.17g" % v for v in row) + "\n")


def _write_snapshots(p, folder, rng, x0, y0, layers):
    """initial, shear_0mm, every 0.1 mm (labelled shear_2mm, shear_4mm where listed) and the
    dense `failure` ones every 0.01 mm around f."""
    snaps = os.path.join(folder, "snapshots")
    os.makedirs(snaps, exist_ok=True)
    plan = [("initial", 0.0, 0.0), ("shear_0mm", 1.0, 0.0)]
    step = p["snapshot_step_mm"]
    for k in range(1, int(round(p["shear_mm"] / step)) + 1):
        s = round(k * step, 10)
        label = "shear_%gmm" % s if abs(s - round(s)) < 1e-9 and round(s) in (2, 4) else "every"
        plan.append((label, 1.0 + s, s))
    f = p["failure_mm"]
    for k in range(-10, 11) if p["dense_failure"] else ():
        s = round(f + 0.01 * k, 10)
        if 0 < s <= p["shear_mm"]:
            plan.append(("failure", 1.0 + s, s))
    plan.sort(key=lambda item: item[1])
    index_rows = []
    for n, (label, t, s) in enumerate(plan):
        if label == "initial":
            # Before consolidation: the same grains spread loosely over the box's height.
            x = x0 + rng.uniform(-0.2, 0.2, len(x0)) * p["diameter_m"]
            y = y0 * 1.6 + rng.uniform(0, 0.3, len(y0)) * p["diameter_m"]
            vx = vy = np.zeros_like(x0)
        else:
            x, y = _positions(p, x0, y0, s, rng)
            vx, vy = _velocities(p, x0, y0, s)
        radius = np.full(len(x0), p["diameter_m"] / 2)
        grains = [(k, x[k], y[k], vx[k], vy[k], 0.0, radius[k], layers[k]) for k in range(len(x0))]
        _write_csv(os.path.join(snaps, "grains_%04d.csv" % n),
                   ["id", "x_m", "y_m", "vx_m_per_s", "vy_m_per_s", "spin_rad_per_s", "radius_m",
                    "layer"], grains)
        _write_csv(os.path.join(snaps, "contacts_%04d.csv" % n),
                   ["kind", "i", "j", "x_m", "y_m", "nx", "ny", "fn_N_per_m", "ft_N_per_m",
                    "fx_N_per_m", "fy_N_per_m"], _contacts(p, x, y, rng))
        xs, hs = _surface(p, s, x0, y0) if label != "initial" else _surface(p, 0.0, x0, y0 * 1.6)
        _write_csv(os.path.join(snaps, "surface_%04d.csv" % n), ["x_m", "surface_y_m"],
                   list(zip(xs, hs)))
        index_rows.append((n, t, s, label))
    _write_csv(os.path.join(snaps, "index.csv"),
               ["index", "time_s", "shear_displacement_mm", "label"], index_rows)


def _summary(p, cols, n_grains):
    d = np.asarray(cols["shear_displacement_mm"])
    upper = np.asarray(cols["contact_force_sum_upper_N_per_m"])
    k = int(np.argmin(np.abs(d - p["failure_mm"]) + (np.asarray(cols["stage"]) != "shear") * 1e9))
    window = (d > d[k]) & (d <= d[k] + 0.2)
    drop = float(upper[k] - upper[window].min())
    steps = int(round((1.0 + p["shear_mm"]) / p["dt_s"]))
    return {
        "config": "synthetic", "grains": n_grains, "dt_s": p["dt_s"], "steps": steps,
        "diameter_m": p["diameter_m"],
        "walls": [{"name": name, "index": i} for i, name in enumerate(WALLS)],
        "shear_plane_y_m": p["plane_y_m"],
        "box": {"width_m": p["width_m"], "shear_plane_y_m": p["plane_y_m"],
                "height_m": p["height_m"]},
        "critical_failure": {"shear_displacement_mm": float(d[k]), "drop_N_per_m": drop,
                             "drop_fraction": drop / float(upper[k]), "x_m": 0.003,
                             "y_m": p["plane_y_m"] + 0.002, "near_wall": "left"},
        "momentum_balance": {"relative_error": 0.004},
        "energy_budget": {"consolidation": {"relative_error": 0.002},
                          "shear": {"relative_error": 0.003}},
        "wall_time_s": 1.5, "particle_steps_per_second": 1.6e7,
    }


def write_run(path, **overrides):
    """Write one synthetic run folder at path; returns the parameters used."""
    unknown = set(overrides) - set(DEFAULTS)
    if unknown:
        raise TypeError("unknown synthetic parameters: %s" % sorted(unknown))
    p = dict(DEFAULTS, **overrides)
    rng = np.random.default_rng(p["seed"])
    os.makedirs(path, exist_ok=True)
    x0, y0 = _lattice(p)
    layers = np.floor(y0 / p["layer_thickness_m"]).astype(int)
    bed_height = y0.max() + p["diameter_m"] / 2 - p["plane_y_m"]
    cols = _series(p, rng, bed_height)
    header = list(cols)
    n = len(cols["time_s"])
    rows = [[cols[c][k] if c == "stage" else float(cols[c][k]) for c in header] for k in range(n)]
    _write_csv(os.path.join(path, "timeseries.csv"), header, rows)
    if p["with_snapshots"]:
        _write_snapshots(p, path, rng, x0, y0, layers)
    with open(os.path.join(path, "summary.json"), "w") as handle:
        json.dump(_summary(p, cols, len(x0)), handle, indent=2)
    with open(os.path.join(path, "config.toml"), "w") as handle:
        handle.write('# synthetic results for the report tests\nname = "synthetic"\n'
                     "seed = %d\ndt_s = %g\n[box]\nwidth_m = %g\nshear_plane_y_m = %g\n"
                     % (p["seed"], p["dt_s"], p["width_m"], p["plane_y_m"]))
    return p
