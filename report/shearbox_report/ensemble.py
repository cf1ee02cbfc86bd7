"""Several runs read as one: the seeds of an ensemble (RESULTS_DIR/seed_1, seed_2, ...) or a
single run, with curves as the mean and a band of spread, and claims counted over the seeds."""

import os
import re
import warnings

import numpy as np

from . import claims, results


def seed_folders(path):
    """The seed_N subfolders that hold a run, in seed order; empty if path is a single run."""
    found = []
    for name in os.listdir(path):
        match = re.fullmatch(r"seed_(\d+)", name)
        if match and results.is_run(os.path.join(path, name)):
            found.append((int(match.group(1)), os.path.join(path, name)))
    return [folder for _, folder in sorted(found)]


def not_a_run(path):
    """Why a folder is neither a shear-box run nor an ensemble of them, in a few words."""
    names = set(os.listdir(path))
    if "sweep.json" in names:
        return "a series (sweep.json): report it on its own, not beside a run"
    if "energy.csv" in names:
        return ("a general scene run (energy.csv, no timeseries.csv): the report draws shear-box "
                "runs only")
    if not names:
        return "empty folder: no timeseries.csv and no seed_N/ run folders"
    return "not a shear-box run: no timeseries.csv and no seed_N/ run folders"


def band(runs, values_of):
    """Mean and spread over runs of a shear-stage quantity values_of(run), on the first run's
    displacement grid: (d, mean, low, high); low and high are None for one run. The band is
    mean +/- one sample standard deviation over the runs (divisor N - 1, as ensemble.csv's)."""
    grid = runs[0].shear("shear_displacement_mm")
    curves = []
    for run in runs:
        values = values_of(run)
        if values is None:
            continue
        d = run.shear("shear_displacement_mm")
        curves.append(np.interp(grid, d, values) if len(d) else np.full(len(grid), np.nan))
    if not curves:
        return grid, None, None, None
    stack = np.vstack(curves)
    mean = np.nanmean(stack, axis=0)
    if len(curves) == 1:
        return grid, mean, None, None
    with warnings.catch_warnings():  # a point that only one seed reaches has no spread: nan, no band
        warnings.simplefilter("ignore", RuntimeWarning)
        spread = np.nanstd(stack, axis=0, ddof=1)
    return grid, mean, mean - spread, mean + spread


class RunSet:
    """One run, or the seeds of an ensemble, with one label for legends and tables."""

    def __init__(self, path):
        self.path = os.path.abspath(path)
        if not os.path.exists(self.path):
            raise results.InputError(path, "no such folder")
        if not os.path.isdir(self.path):
            raise results.InputError(path, "not a folder")
        seeds = seed_folders(self.path)
        if seeds:
            self.runs = [results.Run(folder) for folder in seeds]
        elif results.is_run(self.path):
            self.runs = [results.Run(self.path)]
        else:
            raise results.InputError(path, not_a_run(self.path))
        self.is_ensemble = bool(seeds)
        self.name = os.path.basename(self.path.rstrip(os.sep))
        self._claims = None

    @property
    def first(self):
        """The run whose grains the bed figures (Figs 3-6) show: the single run or seed 1."""
        return self.runs[0]

    def label(self):
        dt = self.first.dt_s()
        text = self.name if dt is None else "%s, dt = %g s" % (self.name, dt)
        if self.is_ensemble:
            text += ", %d seeds" % len(self.runs)
        return text

    def band(self, values_of):
        """Mean and spread over the runs of a shear-stage quantity values_of(run): see band()."""
        return band(self.runs, values_of)

    def column_band(self, column):
        return self.band(lambda run: run.shear(column) if run.has(column) else None)

    def failures_mm(self):
        return [claims.failure_mm(run) for run in self.runs]

    def failures_found_mm(self):
        """f of each run that found one."""
        return np.array([f for f in self.failures_mm() if f is not None and np.isfinite(f)], dtype=float)

    def mean_failure_mm(self):
        """f of the set: its one run's, or over an ensemble the mean of its seeds' (nan if none)."""
        fs = self.failures_found_mm()
        return float(fs.mean()) if len(fs) else float("nan")

    def claims(self):
        """Per run, the seven claim results (cached: the figures and the tables both need them)."""
        if self._claims is None:
            self._claims = [claims.evaluate(run) for run in self.runs]
        return self._claims


def claim_over_seeds(per_run, claim_id):
    """How a claim fares over the runs of a set: (holding, total)."""
    verdicts = [run_claims[claim_id - 1]["holds"] for run_claims in per_run]
    return sum(verdicts), len(verdicts)


def slope_signs_over_seeds(per_run):
    """Claim 5 over an ensemble (DESIGN.md: "the slopes' signs across seeds"): per quantity, in
    how many seeds its slope over [f - INTERLOCK_WINDOW_MM, f] has the claimed sign."""
    counts = {}
    for name in ("contacts_upper", "porosity_upper", "contact_force_sum_upper"):
        signs = [run_claims[4]["measured"].get(name, {}).get("right_sign", False)
                 for run_claims in per_run]
        counts[name] = {"right_sign": int(sum(signs)), "seeds": len(signs)}
    return counts


def combined_claims(runset, compare_sets=()):
    """The list of seven objects of claims.json for the main set: for one run its own result;
    for an ensemble the per-seed results with `holds` = true in a majority of seeds. Results
    of compared sets are attached under `compare`, keyed by their label."""
    per_run = runset.claims()
    out = []
    for claim_id in range(1, 8):
        if runset.is_ensemble:
            holding, total = claim_over_seeds(per_run, claim_id)
            entry = {"id": claim_id, "claim": claims.CLAIMS[claim_id],
                     "measured": {"per_seed": [run_claims[claim_id - 1]["measured"]
                                               for run_claims in per_run]},
                     "threshold": per_run[0][claim_id - 1]["threshold"],
                     "holds": holding * 2 > total, "holds_in_seeds": holding, "seeds": total,
                     "holds_per_seed": [run_claims[claim_id - 1]["holds"]
                                        for run_claims in per_run],
                     "note": "holds = true in a majority of the seeds"}
            if claim_id == 5:
                entry["measured"]["slope_signs"] = slope_signs_over_seeds(per_run)
        else:
            entry = dict(per_run[0][claim_id - 1])
        compare = {}
        for other in compare_sets:
            other_runs = other.claims()
            holding, total = claim_over_seeds(other_runs, claim_id)
            compare[other.label()] = {
                "holds": holding * 2 > total, "holds_in_seeds": holding, "seeds": total,
                "measured": other_runs[0][claim_id - 1]["measured"] if total == 1 else None}
        if compare:
            entry["compare"] = compare
        out.append(entry)
    return out
