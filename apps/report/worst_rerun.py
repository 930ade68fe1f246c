"""A search's worst evaluation run again by the report, in this process through the compiled
bindings (stewartlab._core), for its signals when the search's file did not keep them.

The re-run is the page's replay command (worst_cases.replay_command) done through the bindings:
`stewartlab simulate` loads the study with one trial, every signal kept, the one controller,
Simbody's cross-check off and then the command's --set values (apps/stewartlab/
simulate_command.cpp), and runs it on one thread; this loads and runs it the same way, so it is
the search's evaluation: the same point, trial 0's draws and noise seed, which every evaluation
shares. That is checked, not assumed: the re-run's objective value and status must be the
file's for the worst (the run is deterministic; RELATIVE_TOLERANCE allows for nothing but the
last bits of a float), else its signals are not shown. Its file lives in a temporary folder,
removed when the caller is done with it: nothing is left beside the page."""
import contextlib
import math
import os
import tempfile
from dataclasses import dataclass

import stewartlab
import stewartlab.results as sr
from worst_cases import point_settings

RELATIVE_TOLERANCE = 1e-12


@dataclass(frozen=True)
class Rerun:
    """What the re-run gave: its results file (open while the caller's `with` lasts) and its
    objective value and status, or why it is not the evaluation (problem; '' when it is)."""
    results: object  # stewartlab.results.Results, None when the run failed
    value: float     # NaN: a run cut short (or failed)
    status: str
    problem: str


def available():
    """Whether the report can re-run an evaluation: the compiled bindings are importable."""
    return stewartlab.HAVE_BINDINGS


def same_outcome(value, status, expected_value, expected_status):
    """Same status and the same objective value (both NaN for runs cut short), to
    RELATIVE_TOLERANCE."""
    if status != expected_status:
        return False
    if math.isnan(value) or math.isnan(expected_value):
        return math.isnan(value) and math.isnan(expected_value)
    return math.isclose(value, expected_value, rel_tol=RELATIVE_TOLERANCE, abs_tol=0.0)


@contextlib.contextmanager
def rerun_worst(study_path, search, expected_status):
    """Yields the Rerun of the search's worst evaluation from study_path (the page's
    study.toml), compared with the file's value and expected_status for it; its temporary
    folder is removed on leaving the `with`."""
    from stewartlab import _core  # here: the report runs without the bindings too
    worst = search.worst
    settings = ["plant.crosscheck_every=0"] + point_settings(search, worst)
    with tempfile.TemporaryDirectory(prefix="stewartlab-report-rerun-") as folder:
        out = os.path.join(folder, "worst.h5")
        try:
            study = _core.load_study(study_path, trials=1, timeseries=-1,
                                     controllers=[search.controller], settings=settings)
            _core.run_study(study, out, threads=1)
            results = sr.open(out)
        except (ValueError, RuntimeError) as failure:  # InputError is a ValueError
            yield Rerun(None, math.nan, "not run", f"the re-run failed: {failure}")
            return
        value = float(search.values_in(results)[0])
        status = str(results.status(search.controller)[0])
        expected = float(search.values[worst])
        problem = "" if same_outcome(value, status, expected, expected_status) else (
            f"the re-run's {search.objective} is {value!r} {search.units} (status {status}), "
            f"the file's {expected!r} {search.units} (status {expected_status}): it is not the "
            "search's evaluation")
        yield Rerun(results, value, status, problem)
