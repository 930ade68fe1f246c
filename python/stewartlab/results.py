"""The one reader of stewartlab results files (format version 2, docs/reference/results-format.md).

    import stewartlab.results as sr
    r = sr.open("results/paper.h5")
    r.runs                 # tidy: trial_id, controller, law, status, metric, axis, value, units
    r.trials               # trial_id, seed, every drawn parameter (units: r.trial_units)
    r.timeseries(0)        # one kept trial's signals, one row per controller and sample
    r.config               # the resolved study and model (a dict, from the file's TOML)
    r.model, r.completeness, r.sweeps, r.controllers, r.laws
    r.requirements         # the study's [requirements]: {name: units} (margins: r.metric)

The file is opened as a single-writer/multiple-reader reader, so a running study's file and one
whose writer was killed read too; only whole trials are read (the first len(/trials/id) rows).
`open` first verifies the whole file (every dataset's and attribute's checksum) in a child
process (file_check.py), so that damage raises InputError and never crashes the caller.
Everything but the time series is read at open and the file closed again; `timeseries` opens it
for the one trial asked for. The report (apps/report) and `stewartlab export` read through this
module and nothing else.
"""
import os
import subprocess
import sys
import tomllib
from dataclasses import dataclass

import h5py
import numpy as np
import pandas as pd

from . import file_check
# The file's kind, version and checksums (file_check.py); the errors and the checksum are this
# module's too (sr.InputError, sr.attribute_checksum).
from .file_check import (ATTRIBUTE_CHECKSUM, DamagedError, InputError,  # noqa: F401
                         as_text, attribute_checksum, open_file)

# Per-run datasets that are not metrics: the row's trial, how the run ended, and why.
RUN_BOOKKEEPING = ("trial_id", "status", "message")
SWEEP_ATTRIBUTES = ("base_controller", "sweep_keys", "sweep_values")
# Signals stored once per trial, beside each controller's.
SHARED_SIGNALS = ("t", "q_des", "disturbance")


@dataclass(frozen=True)
class Completeness:
    trials_in: int
    trials_planned: int

    @property
    def complete(self):
        return self.trials_in == self.trials_planned


@dataclass(frozen=True)
class Model:
    """The platform's geometry (m): base joints b_i in the base frame, top joints a_i in the
    plate frame, the allowed leg lengths (shortest, longest)."""
    name: str
    base_points: np.ndarray
    top_points: np.ndarray
    stroke: np.ndarray


def _attribute(value):
    """An HDF5 attribute as a plain Python value (texts as str, arrays as lists)."""
    if isinstance(value, np.ndarray):
        return [_attribute(v) for v in value]
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.generic):
        return value.item()
    return value


def _units(dataset):
    """A dataset's units: one string, or one per column."""
    units = _attribute(dataset.attrs.get("units", ""))
    return units


def _columns(dataset):
    return [as_text(c) for c in dataset.attrs["columns"]] if "columns" in dataset.attrs else None


class Results:
    """What one results file holds; see the module's description."""

    def __init__(self, path):
        self.path = os.fspath(path)
        # Damage that HDF5 does not catch (a flipped byte in a variable-length attribute) can
        # crash the reading process: the file is verified in a child first.
        verify_in_child(self.path)
        with open_file(self.path) as f:
            self.attrs = {key: _attribute(value) for key, value in f.attrs.items()}
            self.config = tomllib.loads(self.attrs["config"])
            self.study = self.attrs.get("study", "")
            self.seed = int(self.attrs.get("seed", 0))
            self.controllers = [str(c) for c in self.attrs["controllers"]]
            trial_ids = f["trials/id"]
            trial_ids.refresh()  # a running study's file grows while it is read
            self.trial_ids = np.asarray(trial_ids[:], dtype=np.int64)
            n = self.trial_ids.size
            self.completeness = Completeness(n, int(self.attrs["trials_planned"]))
            self._read_trials(f, n)
            self._read_runs(f, n)
            self._read_model(f)
            ts = f["timeseries/trial_id"]
            ts.refresh()
            self.timeseries_trials = [int(i) for i in ts[:min(n, ts.shape[0])]]
            self.timeseries_units = self._timeseries_layout(f)
        self._tidy_runs = None

    # --- reading, once, at open ---

    def _read_trials(self, f, n):
        columns = {"trial_id": self.trial_ids, "seed": f["trials/seed"][:n]}
        self.trial_units = {"trial_id": "1", "seed": "1"}
        for name, dataset in f["trials/params"].items():
            columns[name] = dataset[:n]
            self.trial_units[name] = _units(dataset)
        for name, values in columns.items():
            if len(values) != n:
                raise DamagedError(f"/trials/{name} holds fewer rows than /trials/id")
        self.trials = pd.DataFrame(columns)

    def _read_runs(self, f, n):
        self.laws, self.parameters, self.status_names = {}, {}, {}
        self._metrics, self._metric_units, self._metric_columns = {}, {}, {}
        self._status, self._messages = {}, {}
        sweep_rows = []
        for c in self.controllers:
            if c not in f["runs"]:
                raise DamagedError(f"no group /runs/{c} for controller {c}")
            g = f["runs"][c]
            attrs = {key: _attribute(value) for key, value in g.attrs.items()
                     if key != ATTRIBUTE_CHECKSUM}
            self.laws[c] = attrs.get("law", "")
            self.parameters[c] = {k: v for k, v in attrs.items()
                                  if k != "law" and k not in SWEEP_ATTRIBUTES}
            if "base_controller" in attrs:
                # Lists; a one-key sweep's were scalars in files written before.
                keys, values = (v if isinstance(v, list) else [v]
                                for v in (attrs["sweep_keys"], attrs["sweep_values"]))
                for key, value in zip(keys, values):
                    sweep_rows.append({"controller": c, "base_controller":
                                       attrs["base_controller"], "key": key,
                                       "value": float(value)})
            ids = g["trial_id"][:n]
            if len(ids) != n or not np.array_equal(ids, self.trial_ids):
                raise DamagedError(f"/runs/{c}/trial_id is not /trials/id row for row")
            mapping = h5py.check_enum_dtype(g["status"].dtype)
            self.status_names[c] = {code: name for name, code in mapping.items()}
            codes = g["status"][:n]
            self._status[c] = np.array([self.status_names[c].get(int(s), str(s)) for s in codes],
                                       dtype=object)
            self._messages[c] = np.array([as_text(m) for m in g["message"][:n]], dtype=object)
            metrics, units, columns = {}, {}, {}
            for name, dataset in g.items():
                if name in RUN_BOOKKEEPING:
                    continue
                values = dataset[:n]
                if values.shape[0] != n:
                    raise DamagedError(f"/runs/{c}/{name} holds fewer rows than /trials/id")
                metrics[name] = values
                units[name] = _units(dataset)
                columns[name] = _columns(dataset)
            self._metrics[c], self._metric_units[c], self._metric_columns[c] = (
                metrics, units, columns)
        self.sweeps = pd.DataFrame(sweep_rows, columns=["controller", "base_controller", "key",
                                                         "value"])

    def _read_model(self, f):
        m = f["model"]
        self.model = Model(name=as_text(m.attrs.get("name", "")),
                           base_points=m["base_points"][()], top_points=m["top_points"][()],
                           stroke=m["stroke"][()])

    # --- the tidy tables ---

    def metric(self, controller, name):
        """One metric of one controller over the whole trials, in trial order (rows aligned
        with `trial_ids`): shape (trials,) or (trials, 6)."""
        self._check_controller(controller)
        return self._metrics[controller][name]

    @property
    def requirements(self):
        """The study's requirements ([requirements] of its study file) as {name: units of its
        margin}, in the study's order; {} for a study without any. Requirement k of controller
        c: `metric(c, "requirement_margin")[:, k]` (its signed robustness margin, -inf for a run
        cut short) and `metric(c, "requirement_pass")[:, k]` (1: met, margin >= 0); in `runs`,
        their `axis` is the requirement's name."""
        if not self.controllers or "requirement_margin" not in self._metrics[self.controllers[0]]:
            return {}
        c = self.controllers[0]
        return dict(zip(self._metric_columns[c]["requirement_margin"],
                        self._metric_units[c]["requirement_margin"]))

    def metric_names(self, controller):
        self._check_controller(controller)
        return list(self._metrics[controller])

    def metric_units(self, controller, name):
        """A metric's units: one string, or one per column (axes or legs)."""
        return self._metric_units[controller][name]

    def status(self, controller):
        """Decoded run status ('ok', 'diverged', ...) per trial, in trial order."""
        self._check_controller(controller)
        return self._status[controller]

    def message(self, controller):
        self._check_controller(controller)
        return self._messages[controller]

    @property
    def outcomes(self):
        """One row per run: trial_id, controller, law, status, message."""
        frames = [pd.DataFrame({"trial_id": self.trial_ids, "controller": c, "law": self.laws[c],
                                "status": self._status[c], "message": self._messages[c]})
                  for c in self.controllers]
        return pd.concat(frames, ignore_index=True)

    @property
    def runs(self):
        """Tidy: one row per trial, controller, metric and axis (or leg); `axis` is empty for
        metrics with one value per run. Built on first use."""
        if self._tidy_runs is None:
            frames = []
            for c in self.controllers:
                for name, values in self._metrics[c].items():
                    units = self._metric_units[c][name]
                    if values.ndim == 1:
                        axes, unit_list, flat = [""], [units], values[:, None]
                    else:
                        axes = self._metric_columns[c][name] or [str(k) for k in
                                                                 range(values.shape[1])]
                        unit_list = units if isinstance(units, list) else [units] * len(axes)
                        flat = values
                    k = len(axes)
                    frames.append(pd.DataFrame({
                        "trial_id": np.repeat(self.trial_ids, k), "controller": c,
                        "law": self.laws[c], "status": np.repeat(self._status[c], k),
                        "metric": name, "axis": np.tile(axes, len(self.trial_ids)),
                        "value": flat.reshape(-1).astype(float),
                        "units": np.tile(unit_list, len(self.trial_ids))}))
            runs = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(
                columns=["trial_id", "controller", "law", "status", "metric", "axis", "value",
                         "units"])
            for column in ("controller", "law", "status", "metric", "axis", "units"):
                runs[column] = runs[column].astype("category")
            self._tidy_runs = runs
        return self._tidy_runs

    def timeseries(self, trial_id, controllers=None):
        """The signals of one kept trial: one row per controller and sample up to the run's
        end, columns trial_id, controller, sample, t, then one column per signal and axis or
        leg (e_X, force_leg1, q_des_X, disturbance_leg1, energy, ...). Units per column are in
        `timeseries_units`."""
        trial_id = int(trial_id)
        if trial_id not in self.timeseries_trials:
            raise InputError(f"{self.path}: no signals of trial {trial_id} (trials with "
                             f"signals: {self.timeseries_trials})")
        chosen = self.controllers if controllers is None else list(controllers)
        for c in chosen:
            self._check_controller(c)
        row = self.timeseries_trials.index(trial_id)
        frames = []
        with open_file(self.path) as f:
            ts = f["timeseries"]
            shared = {}
            for name in SHARED_SIGNALS:
                shared.update(self._signal_columns(ts[name], name, row))
            for c in chosen:
                g = ts[c]
                n = int(g["samples"][row])
                columns = {"trial_id": np.full(n, trial_id), "controller": c,
                           "sample": np.arange(n)}
                columns.update({k: v[:n] for k, v in shared.items()})
                for name, dataset in g.items():
                    if name != "samples":
                        columns.update({k: v[:n] for k, v in
                                        self._signal_columns(dataset, name, row).items()})
                frames.append(pd.DataFrame(columns))
        return pd.concat(frames, ignore_index=True)

    @staticmethod
    def _column_names(dataset, name):
        """(column name, units) of each column a signal gives: e -> e_X ... e_gamma."""
        unit = _units(dataset)
        if dataset.ndim == 2:
            return [(name, unit)]
        axes = _columns(dataset) or [str(k) for k in range(dataset.shape[-1])]
        units = unit if isinstance(unit, list) else [unit] * len(axes)
        return [(f"{name}_{axis}", u) for axis, u in zip(axes, units)]

    def _timeseries_layout(self, f):
        """Column -> units of `timeseries`' frames (from the attributes alone)."""
        units = {"trial_id": "1", "controller": "", "sample": "1"}
        ts = f["timeseries"]
        for name in SHARED_SIGNALS:
            units.update(self._column_names(ts[name], name))
        for c in self.controllers:
            for name, dataset in ts[c].items():
                if name != "samples":
                    units.update(self._column_names(dataset, name))
        return units

    def _signal_columns(self, dataset, name, row):
        values = dataset[row]
        names = self._column_names(dataset, name)
        if values.ndim == 1:
            return {name: values}
        return {column: values[:, k] for k, (column, _) in enumerate(names)}

    def _check_controller(self, controller):
        if controller not in self._metrics:
            raise InputError(f"no controller {controller} in {self.path} (it has: "
                             f"{', '.join(self.controllers)})")


def open(path):  # noqa: A001 - the package's entry point reads as stewartlab.results.open
    """Reads a results file; see the module's description."""
    return Results(path)


def verify_in_child(path):
    """Damage that HDF5 does not catch can crash the process reading it: verify in a child
    first (file_check.py, run as a script: it needs neither this package nor pandas), so that
    a crash is reported as damage (InputError), not as the caller's crash."""
    done = subprocess.run([sys.executable, "-P", file_check.__file__, "--verify", path],
                          capture_output=True, text=True)
    if done.returncode < 0:
        raise InputError(f"{path}: damaged: reading it crashed the HDF5 library "
                         f"(signal {-done.returncode})")
    if done.returncode != 0:
        raise InputError(done.stderr.strip().removeprefix("error: ") or f"{path}: damaged")


def run_on_file(program, path, action, damaged=()):
    """A command's work on a results file, `action()` (which opens it: `open` verifies it), as
    its exit code: 0
    done; 2 for bad input or a damaged or incomplete file (also the `damaged` exception types a
    command adds); 1 for a system error (h5py reports unreadable data as OSError too; writing
    into a folder that turned unwritable). Errors go to stderr, prefixed with `program`."""
    try:
        action()
    except InputError as err:
        print(f"{program}: error: {err}", file=sys.stderr)
        return 2
    except (DamagedError, KeyError, IndexError, ValueError, TypeError, *damaged) as err:
        print(f"{program}: error: {path}: damaged or incomplete results file "
              f"({type(err).__name__}: {err})", file=sys.stderr)
        return 2
    except OSError as err:
        print(f"{program}: error: {err}", file=sys.stderr)
        return 1
    return 0

