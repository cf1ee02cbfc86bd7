"""Loading one run folder (docs/outputs.md): time series, summary, snapshots, box geometry."""

import csv
import json
import os

import numpy as np

# Defaults of DESIGN.md section 2, used only when summary.json does not say (the report lists
# every value it had to assume, so a missing key is visible, not silent).
DEFAULTS = {
    "diameter_m": 1e-3,
    "shear_plane_y_m": 0.024,
    "width_m": 0.060,
    "height_m": 0.120,
    "left_x_m": 0.0,
    "lip_length_m": 0.010,
}


class InputError(Exception):
    """A folder the report cannot use (missing, not a run, an empty or unreadable file): the
    command line prints `shearbox report: <folder>: <problem>` and exits with code 2."""

    def __init__(self, folder, problem):
        super().__init__("%s: %s" % (folder, problem))
        self.folder = folder
        self.problem = problem


def read_table(path):
    """A CSV file of docs/outputs.md as {column: array}; numeric columns as float, others as str."""
    with open(path, newline="") as handle:
        reader = csv.reader(handle)
        first = next(reader, None)
        if first is None:
            raise InputError(os.path.dirname(path), "%s is empty" % os.path.basename(path))
        header = [name.strip() for name in first]
        rows = [row for row in reader if row]
    columns = {}
    for k, name in enumerate(header):
        values = [row[k] if k < len(row) else "" for row in rows]
        columns[name] = _as_array(values)
    return columns


def _as_array(values):
    """Float array if every value parses (empty -> NaN), else the strings themselves."""
    try:
        return np.array([float(v) if v.strip() != "" else np.nan for v in values], dtype=float)
    except ValueError:
        return np.array([v.strip() for v in values], dtype=object)


def _lookup(summary, paths):
    """First value found in summary.json along any of the key paths, with the path it came from."""
    for path in paths:
        node = summary
        for key in path:
            if not isinstance(node, dict) or key not in node:
                break
            node = node[key]
        else:
            if isinstance(node, (int, float)) and not isinstance(node, bool):
                return float(node), ".".join(path)
    return None, None


class Geometry:
    """The box and the grain size, each with where it came from (a summary.json key or a default)."""

    def __init__(self, summary, grain_radii=None):
        self.source = {}
        self.diameter_m = self._get(summary, "diameter_m", [("diameter_m",)])
        if self.source["diameter_m"] == "default" and grain_radii is not None and len(grain_radii):
            # No key: the grains themselves say how big they are.
            self.diameter_m = 2.0 * float(np.median(grain_radii))
            self.source["diameter_m"] = "snapshot radius_m (median)"
        self.shear_plane_y_m = self._get(summary, "shear_plane_y_m", [
            ("box", "shear_plane_y_m"), ("shear_plane_y_m",)])
        self.width_m = self._get(summary, "width_m", [("box", "width_m")])
        self.height_m = self._get(summary, "height_m", [("box", "height_m")])
        self.left_x_m = self._get(summary, "left_x_m", [("box", "left_x_m")])
        self.lip_length_m = self._get(summary, "lip_length_m", [("box", "lip_length_m")])
        box = summary.get("box") if isinstance(summary.get("box"), dict) else {}
        # +1: the lower box moves +x (the paper's), -1: -x, the lips mirrored.
        self.direction = -1 if box.get("direction") == "-x" else 1
        self.source["direction"] = "box.direction" if "direction" in box else "default"

    def _get(self, summary, name, paths):
        value, path = _lookup(summary, paths)
        if value is None:
            self.source[name] = "default"
            return DEFAULTS[name]
        self.source[name] = path
        return value

    @property
    def right_x_m(self):
        """The upper box's right wall (the leading one, which measures the paper's shear force,
        when the lower box moves +x)."""
        return self.left_x_m + self.width_m

    @property
    def radius_m(self):
        return 0.5 * self.diameter_m


class Run:
    """One run folder: timeseries.csv, summary.json, config.toml and snapshots/."""

    def __init__(self, path):
        self.path = os.path.abspath(path)
        self.name = os.path.basename(self.path.rstrip(os.sep))
        self.series = read_table(os.path.join(self.path, "timeseries.csv"))
        self.summary = self._read_summary()
        self.config_text = self._read_text("config.toml")
        self.snapshots = self._read_index()
        self._cache = {}
        self.geometry = Geometry(self.summary, self._first_radii())

    def _read_summary(self):
        path = os.path.join(self.path, "summary.json")
        if not os.path.exists(path):
            return {}
        with open(path) as handle:
            try:
                return json.load(handle)
            except ValueError as error:
                raise InputError(self.path, "summary.json is not valid JSON (%s)" % error) from None

    def _read_text(self, name):
        path = os.path.join(self.path, name)
        if not os.path.exists(path):
            return ""
        with open(path) as handle:
            return handle.read()

    def _read_index(self):
        path = os.path.join(self.path, "snapshots", "index.csv")
        if not os.path.exists(path):
            return {"index": np.array([]), "time_s": np.array([]),
                    "shear_displacement_mm": np.array([]), "label": np.array([], dtype=object)}
        table = read_table(path)
        table["label"] = np.array([str(v) for v in table.get("label", [])], dtype=object)
        return table

    def _first_radii(self):
        if len(self.snapshots["index"]) == 0:
            return None
        grains = self.grains(int(self.snapshots["index"][0]))
        return None if grains is None else grains.get("radius_m")

    # --- the time series -------------------------------------------------------------------
    def has(self, column):
        return column in self.series

    def column(self, column, stage=None):
        """A time-series column, optionally only the rows of one stage ('consolidation',
        'loading' with a lid, or 'shear')."""
        values = self.series[column]
        if stage is None:
            return values
        return values[self.stage_mask(stage)]

    def stage_mask(self, stage):
        key = ("stage", stage)
        if key not in self._cache:
            if "stage" in self.series:
                mask = np.array([str(s) == stage for s in self.series["stage"]], dtype=bool)
            else:
                # No stage column: a row is part of the shear stage once the box has moved.
                moved = self.series["shear_displacement_mm"] > 0
                mask = moved if stage == "shear" else ~moved
            self._cache[key] = mask
        return self._cache[key]

    def shear(self, column):
        return self.column(column, "shear")

    # --- the summary -----------------------------------------------------------------------
    def failure_mm(self):
        """The critical failure's displacement f as summary.json reports it (None if absent)."""
        value, _ = _lookup(self.summary, [("critical_failure", "shear_displacement_mm")])
        return value

    def failure_window_mm(self, default):
        """The shear within which the run sought the failure's drop (shear_box.record.failure_window),
        or `default` for a summary written before summary.json gave it."""
        value, _ = _lookup(self.summary, [("failure_window_mm",)])
        return default if value is None else value

    def dt_s(self):
        value, _ = _lookup(self.summary, [("dt_s",)])
        return value

    # --- snapshots -------------------------------------------------------------------------
    def _snapshot_file(self, kind, index):
        path = os.path.join(self.path, "snapshots", "%s_%04d.csv" % (kind, index))
        return path if os.path.exists(path) else None

    def _snapshot(self, kind, index):
        key = (kind, index)
        if key not in self._cache:
            path = self._snapshot_file(kind, index)
            self._cache[key] = None if path is None else read_table(path)
        return self._cache[key]

    def grains(self, index):
        return self._snapshot("grains", index)

    def contacts(self, index):
        return self._snapshot("contacts", index)

    def surface(self, index):
        return self._snapshot("surface", index)


def is_run(path):
    return os.path.isfile(os.path.join(path, "timeseries.csv"))
