"""The statistics the claim tests use: least squares, AR(1)-corrected standard errors, Pearson r,
runs of a condition, and the largest drop within a displacement window."""

import numpy as np

# Displacements built by summing rows' steps (2.37 - 0.87, 0.1 x 7) miss the edge they should land
# on by round-off: window edges and equal distances are compared with this much room, in mm.
EDGE_MM = 1e-9


def linear_fit(x, y):
    """Least-squares y = a + b x: (a, b, residuals). Needs two distinct x."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    xm = x.mean()
    sxx = np.sum((x - xm) ** 2)
    b = np.sum((x - xm) * (y - y.mean())) / sxx
    a = y.mean() - b * xm
    return a, b, y - (a + b * x)


def lag1_autocorrelation(residuals):
    r = np.asarray(residuals, dtype=float)
    r = r - r.mean()
    denominator = np.sum(r * r)
    if len(r) < 3 or denominator == 0:
        return 0.0
    return float(np.sum(r[1:] * r[:-1]) / denominator)


def slope_with_ar1_error(x, y):
    """Slope of y on x with its standard error corrected for lag-1 autocorrelation of the
    residuals: effective n = n (1 - rho) / (1 + rho), the residual variance divided by n_eff - 2.
    rho is clipped to [0, 0.99]: anticorrelated residuals must not buy extra confidence.
    Returns a dict: slope, se, t (= slope/se), rho, n, n_eff."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    ok = np.isfinite(x) & np.isfinite(y)
    x, y = x[ok], y[ok]
    n = len(x)
    out = {"slope": float("nan"), "se": float("inf"), "t": 0.0, "rho": float("nan"),
           "n": n, "n_eff": 0.0}
    if n < 3 or np.ptp(x) == 0:
        return out
    _, b, residuals = linear_fit(x, y)
    rho = lag1_autocorrelation(residuals)
    rho_used = min(max(rho, 0.0), 0.99)
    n_eff = n * (1.0 - rho_used) / (1.0 + rho_used)
    sxx = np.sum((x - x.mean()) ** 2)
    se = float("inf")
    if n_eff > 2:
        se = float(np.sqrt(np.sum(residuals ** 2) / (n_eff - 2) / sxx))
    out.update(slope=float(b), se=se, rho=float(rho), n_eff=float(n_eff))
    if se == 0:  # a perfect straight line: as significant as it gets
        out["t"] = float(np.sign(b)) * float("inf")
    elif np.isfinite(se):
        out["t"] = float(b / se)
    return out


def pearson(a, b):
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    ok = np.isfinite(a) & np.isfinite(b)
    a, b = a[ok], b[ok]
    if len(a) < 3 or np.std(a) == 0 or np.std(b) == 0:
        return float("nan")
    return float(np.corrcoef(a, b)[0, 1])


def detrended(x, y):
    """y with its least-squares linear trend in x removed."""
    return linear_fit(x, y)[2]


def runs(condition):
    """Maximal runs of consecutive True as (first, last) index pairs, inclusive."""
    condition = np.asarray(condition, dtype=bool)
    edges = np.diff(np.concatenate([[0], condition.astype(int), [0]]))
    starts = np.flatnonzero(edges == 1)
    ends = np.flatnonzero(edges == -1) - 1
    return list(zip(starts.tolist(), ends.tolist()))


def drop_after(d, u, i, window_mm):
    """Drop of u from row i to its lowest value within the next window_mm of displacement:
    (drop, row of the lowest value); (0, i) if no row follows."""
    end = np.searchsorted(d, d[i] + window_mm + EDGE_MM, side="right")
    if end <= i + 1:
        return 0.0, i
    j = i + 1 + int(np.argmin(u[i + 1:end]))
    return float(u[i] - u[j]), j


def largest_drop(d, u, window_mm):
    """The largest fall of u within window_mm of displacement, taken at the row it falls from
    (the peak that precedes it): (peak row, drop, trough row)."""
    best = (0, -np.inf, 0)
    for i in range(len(d) - 1):
        drop, j = drop_after(d, u, i, window_mm)
        if drop > best[1]:
            best = (i, drop, j)
    return best
