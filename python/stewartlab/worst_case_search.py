"""stewartlab.run_search: the worst-case search of `stewartlab search` from Python
(docs/guide/python.md). It loads the study as the command does (for the one controller `law`,
with its model, plant and --set overrides), runs the library's search (stewartlab._core,
lib/stewartlab/search/) into the same file the command writes with the same arguments, and
returns what the command prints, as a SearchResult. stewartlab.search reads the file.
"""
import os
import statistics
from dataclasses import dataclass

from . import _core

# load_study's overrides that `stewartlab search` has no option for: a Study loaded with one
# of them has no command that writes its search's file (settings= does what they do).
NO_SEARCH_OPTION = ("trials", "seed", "timeseries", "duration", "control_rate", "nominal")


@dataclass(frozen=True)
class SearchResult:
    out: str                # the search's results file
    controller: str
    objective: str          # a metric's name or a requirement's (as the file records it)
    objective_units: str
    value: object           # the worst value found (None: the worst run was cut short)
    status: str             # the worst run's status ("ok" or how it was cut short)
    trial: int              # the worst evaluation's trial in `out`
    point: dict             # [uncertainty] key -> value there, in units[key]
    units: dict             # [uncertainty] key -> its unit
    margins: dict           # requirement name -> its margin at the worst point
    evaluations: int        # evaluations spent
    replay: list            # the `stewartlab simulate` command's words that replay the worst
    noise_values: list      # the worst point re-run on trials 0..K-1's noise (None: cut short)
    verified: object        # its value on the verify plant (None: not asked or cut short)

    @property
    def noise_range(self):
        """(min, median, max) of the noise re-runs that ended ok (None: there is none), as the
        command prints them."""
        ok = [v for v in self.noise_values if v is not None]
        return (min(ok), statistics.median(ok), max(ok)) if ok else None


def _source(study, model, plant, settings):
    """(path, model, plant, settings, directory) the search loads its study with: the path's
    and overrides given, or those a Study was loaded with (in the directory it was loaded in)."""
    if isinstance(study, (str, os.PathLike)):
        return os.fspath(study), model, plant, list(settings), os.getcwd()
    arguments = getattr(study, "_load_arguments", None)
    if arguments is None:
        raise _core.InputError("run_search: study must be a study file's path or a Study from "
                               "load_study()")
    if model or plant or settings:
        raise _core.InputError("run_search: model, plant and settings go with a study file's "
                               "path; a Study keeps those it was loaded with")
    for name in NO_SEARCH_OPTION:
        if arguments[name] not in (None, False):
            raise _core.InputError(f"run_search: the Study was loaded with {name}="
                                   f"{arguments[name]!r}, which `stewartlab search` has no "
                                   "option for: load it with settings (--set) instead")
    return (arguments["path"], arguments["model"], arguments["plant"],
            list(arguments["settings"]), study._load_directory)


def _load(path, model, plant, law, settings, directory):
    """The study as `stewartlab search` loads it, relative paths against `directory`."""
    def here(p):
        return p if not p or os.path.isabs(p) or directory == os.getcwd() else os.path.join(
            directory, p)
    return _core.load_study(here(path), model=here(model), plant=plant, controllers=[law],
                            settings=settings)


def run_search(study, *, law, objective, budget, out="search.h5", method="optimizer",
               noise_seeds=10, verify=None, threads=0, overwrite=False, resume=False, model="",
               plant="", settings=(), stop_wait=30.0):
    """Searches the study's [uncertainty] box for the realization that makes the controller
    `law` worst, as `stewartlab search STUDY --law LAW --objective OBJ --budget N` does, and
    writes the same file (`out`, default search.h5).

    study: a study file's path (with model, plant and settings: --model, --plant and the
    --set KEY=VALUE texts) or a Study from load_study() (its own path and overrides; those the
    command has no option for are refused). objective: "final_error", "itse", "peak_force",
    "saturation_time" or "requirement NAME" (a string or its words). method: "corners",
    "sobol" or "optimizer". noise_seeds: K re-runs of the worst point (0: none). verify: None or
    a plant ("simbody") to re-run the worst point on. threads: 0 for one per core. resume:
    continue the search a stopped or killed run of the same call left in `out` (as --resume:
    the trials there are taken as recorded, the others run; the file's search must be this one).

    Runs without the GIL. Ctrl-C stops it as on the command line: no new batch starts (the
    running one gets at most stop_wait seconds, 0 to 1e6), the evaluations so far stay in the
    file (resume=True continues it), and KeyboardInterrupt is raised saying so. Bad input
    raises InputError (a ValueError) naming the keyword ("budget=0: must be at least 1
    evaluation"). Returns a SearchResult.
    """
    path, model, plant, settings, directory = _source(study, model, plant, settings)
    words = objective.split() if isinstance(objective, str) else list(objective)
    loaded = _load(path, model, plant, law, settings, directory)
    verifying = None
    if verify is not None:
        _core._check_verify_plant(verify)
        verifying = _load(path, model, verify, law, settings, directory)
    found = _core._run_search(loaded, law, words, budget, method, out, overwrite, resume, threads,
                              noise_seeds, verifying, verify or "", stop_wait)
    controller = loaded.controllers[0]["name"]
    replay = _core._search_replay_command(path, model, plant, settings, controller,
                                          found.pop("fixing_options"))
    return SearchResult(out=out, controller=controller, replay=replay, **found)
