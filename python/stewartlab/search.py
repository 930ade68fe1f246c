"""A worst-case search's results file (`stewartlab search`, docs/guide/command-line.md) read as
a search: what it made worst, the objective's value of every evaluation, the worst one, and
the box it searched.

    import stewartlab.results as sr, stewartlab.search as ss
    r = sr.open("search.h5")
    s = ss.read(r)            # None for a file that is not a search's
    s.values, s.worst, s.running_worst(), s.box, s.unit_point(row)
    s.values_in(sr.open("replay.h5"))   # the objective in a replay of an evaluation

A search file is an ordinary results file of one controller whose resolved configuration holds
a top-level [search] table (objective, objective_kind, method, budget, batches); each evaluation
is a trial, in the order the search ran them. The file does not store the objective's values:
they are computed here from the run's metrics as the search defines them
(lib/stewartlab/study/search_objective.cpp): final_error the largest max |e| over the final
window on X, Y, Z, itse the sum over X, Y, Z, peak_force and saturation_time the largest over
the legs, a requirement's objective its margin. A search file from before the table recorded
objective_kind and batches is refused (its objective is ambiguous when a requirement is named
like a metric).
"""
from dataclasses import dataclass

import numpy as np

from .results import InputError

# objective -> (the run's metric, how its columns make the objective's value; its units are
# the metric's first column's).
METRIC_OBJECTIVES = {
    "final_error": ("max_abs_error_final", lambda v: v[:, :3].max(axis=1)),
    "itse": ("itse", lambda v: v[:, :3].sum(axis=1)),
    "peak_force": ("peak_force", lambda v: v.max(axis=1)),
    "saturation_time": ("saturation_time", lambda v: v.max(axis=1)),
}


@dataclass(frozen=True)
class Dimension:
    """One drawn quantity of the box: its [uncertainty] key (and /trials/params column), its
    bounds and units."""
    key: str
    low: float
    high: float
    units: str


@dataclass(frozen=True)
class Search:
    controller: str
    objective: str           # a metric's name or a requirement's
    requirement: bool        # the objective is a requirement's margin (worse: lower)
    units: str
    method: str
    budget: int
    trial_ids: np.ndarray    # the evaluations, in the order the search ran them
    values: np.ndarray       # the objective's value per evaluation (NaN: a run cut short)
    ok: np.ndarray           # per evaluation: the run ended ok
    box: tuple               # of Dimension, in the file's /trials/params order
    points: np.ndarray       # (evaluations, dimensions): each evaluation's values
    batches: tuple           # the sizes of the batches the search runs, in order (a stopped
                             # search's file holds the first of them)

    @property
    def worst(self):
        """Row of the worst evaluation, as the search picks it: the first run cut short, else
        the first of the highest metric (the lowest margin)."""
        if not self.ok.all():
            return int(np.flatnonzero(~self.ok)[0])
        return int(np.argmin(self.values) if self.requirement else np.argmax(self.values))

    def running_worst(self):
        """Per evaluation, the worst value of the ok runs up to it (NaN before the first)."""
        signed = np.where(self.ok, self.values, np.nan)
        if self.requirement:
            signed = -signed
        running = np.fmax.accumulate(signed)
        return -running if self.requirement else running

    def batch_starts(self):
        """The rows at which the batches in the file start (the first is 0)."""
        starts = np.cumsum((0,) + self.batches[:-1])
        return starts[starts < self.trial_ids.size]

    def values_in(self, results):
        """The objective's value per trial of another results file of the search's study and
        controller (a replay of an evaluation: `stewartlab simulate`), as `values`."""
        return objective_values(results, self.controller, self.objective,
                                "requirement" if self.requirement else "metric")[0]

    def unit_point(self, row):
        """An evaluation's point in the unit cube of the box (0: a range's low, 1: its high)."""
        low = np.array([d.low for d in self.box])
        high = np.array([d.high for d in self.box])
        return (self.points[row] - low) / (high - low)


def _bounds(entry, values):
    """(low, high) of an [uncertainty] entry: [low, high] or a table with low and high (the
    searchable distributions); the evaluations' range for any other form."""
    if isinstance(entry, list) and len(entry) == 2:
        return float(entry[0]), float(entry[1])
    if isinstance(entry, dict) and "low" in entry and "high" in entry:
        return float(entry["low"]), float(entry["high"])
    return float(np.min(values)), float(np.max(values))


def objective_values(results, controller, name, kind):
    """(value per trial, units) of a search's objective `name` (objective_kind `kind`: metric
    or requirement) in a results file of its study: a search's, or a replay of an evaluation
    (`stewartlab simulate`). NaN for a run cut short."""
    if kind == "metric" and name in METRIC_OBJECTIVES:
        metric, combine = METRIC_OBJECTIVES[name]
        values = combine(np.asarray(results.metric(controller, metric), dtype=float))
        units = results.metric_units(controller, metric)
        units = units[0] if isinstance(units, list) else units
    elif kind == "requirement" and name in results.requirements:
        k = list(results.requirements).index(name)
        values = np.asarray(results.metric(controller, "requirement_margin"), dtype=float)[:, k]
        units = results.requirements[name]
    else:
        raise InputError(f"{results.path}: [search] objective '{name}' (objective_kind "
                         f"'{kind}') is neither a metric ({', '.join(METRIC_OBJECTIVES)}) nor "
                         "a requirement of the study")
    ok = np.asarray(results.status(controller) == "ok")
    return np.where(ok, values, np.nan), units


def read(results):
    """The search a results file holds (stewartlab.results.Results), or None when its
    configuration has no [search] table."""
    record = results.config.get("search")
    if record is None:
        return None
    missing = [key for key in ("objective_kind", "batches") if key not in record]
    if missing:
        raise InputError(f"{results.path}: its [search] table lacks {' and '.join(missing)}: a "
                         "search file from before they were recorded, whose objective is "
                         "ambiguous when a requirement is named like a metric; run the search "
                         "again")
    controller = results.controllers[0]
    name, kind = str(record["objective"]), str(record["objective_kind"])
    values, units = objective_values(results, controller, name, kind)
    ok = np.asarray(results.status(controller) == "ok")
    uncertainty = results.config["study"].get("uncertainty", {})
    keys = [c for c in results.trials.columns if c not in ("trial_id", "seed")]
    points = results.trials[keys].to_numpy(dtype=float)
    box = tuple(Dimension(key, *_bounds(uncertainty.get(key), points[:, j]),
                          str(results.trial_units.get(key, "")))
                for j, key in enumerate(keys))
    return Search(controller=controller, objective=name, requirement=kind == "requirement",
                  units=units, method=str(record["method"]), budget=int(record["budget"]),
                  trial_ids=np.asarray(results.trial_ids), values=values, ok=ok, box=box,
                  points=points, batches=tuple(int(b) for b in record["batches"]))
