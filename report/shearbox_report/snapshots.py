"""Choosing snapshots by shear displacement (snapshots/index.csv) and matching grains across them."""

import numpy as np

from . import stats


def _shear_rows(run):
    """Rows of the index taken during or at the start of shear: all but the `initial` one."""
    labels = run.snapshots["label"]
    return np.array([str(label) != "initial" for label in labels], dtype=bool)


def initial(run):
    """The bed as generated, before consolidation (Fig. 3a)."""
    labels = run.snapshots["label"]
    for k, label in enumerate(labels):
        if str(label) == "initial":
            return int(run.snapshots["index"][k])
    return int(run.snapshots["index"][0]) if len(labels) else None


def nearest(run, displacement_mm, after_mm=None, before_mm=None):
    """The shear snapshot nearest a displacement; among equals the latest in time, because a
    snapshot at 0 mm taken at the end of consolidation is the state at the start of shear."""
    mask = _shear_rows(run)
    d = run.snapshots["shear_displacement_mm"]
    if after_mm is not None:
        mask &= d > after_mm
    if before_mm is not None:
        mask &= d <= before_mm
    if not mask.any():
        return None
    candidates = np.flatnonzero(mask)
    distance = np.abs(d[candidates] - displacement_mm)
    best = candidates[distance <= distance.min() + stats.EDGE_MM]
    latest = best[np.argmax(run.snapshots["time_s"][best])]
    return int(run.snapshots["index"][latest])


def last(run):
    """The last shear snapshot (4 mm in the paper's run)."""
    mask = _shear_rows(run)
    if not mask.any():
        return None
    candidates = np.flatnonzero(mask)
    latest = candidates[np.argmax(run.snapshots["time_s"][candidates])]
    return int(run.snapshots["index"][latest])


def displacement_of(run, index):
    k = np.flatnonzero(run.snapshots["index"] == index)
    return float(run.snapshots["shear_displacement_mm"][k[0]]) if len(k) else float("nan")


def in_time_order(run):
    """Every shear snapshot, earliest first (the grains' displacement loci)."""
    mask = _shear_rows(run)
    candidates = np.flatnonzero(mask)
    order = candidates[np.argsort(run.snapshots["time_s"][candidates], kind="stable")]
    return [int(run.snapshots["index"][k]) for k in order]


def match(grains_a, grains_b):
    """Positions in both snapshots of the grains present in both, matched by id."""
    ids_a = grains_a["id"].astype(np.int64)
    ids_b = grains_b["id"].astype(np.int64)
    common, ia, ib = np.intersect1d(ids_a, ids_b, return_indices=True)
    return common, ia, ib
