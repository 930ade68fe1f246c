"""stewartlab's Python side: analysis of results files (the compiled bindings join this package).

    import stewartlab.results as sr
    r = sr.open("results/paper.h5")        # tidy runs, trials, timeseries(trial), config, model
    import stewartlab.search as ss
    ss.read(r)                             # a search file's objective values, worst and box
    import stewartlab.stats as st
    st.describe(values)                    # median, IQR, 5th/95th percentiles
    st.wilson_interval(failures, runs)     # a rate with its Wilson 95 % interval
    st.exact_interval(failures, runs)      # ... with its exact (Clopper-Pearson) one
    st.paired_comparison(law, reference)   # win rate, median paired ratio, Wilcoxon p-value
    st.sensitivity(params, metric)         # Spearman and partial rank correlations, ranked
    st.pareto_front(cost_a, cost_b)        # the non-dominated points of two costs
    python3 -m stewartlab.export F.h5 --csv DIR   # the tidy tables as CSV (stewartlab export)
"""

# The compiled bindings (stewartlab._core, built by CMake into <build>/python/stewartlab/, which
# scripts/setup.sh's .pth or PYTHONPATH puts on the path beside this directory): re-exported here
# when built, so that `stewartlab.run_closed_loop` etc. work; the analysis modules need none of it.
# Its run_study is study_processes': the bindings' one, on one process or on several; its
# run_search is worst_case_search's (the `search` command's search, from Python).
import pkgutil as _pkgutil

__path__ = _pkgutil.extend_path(__path__, __name__)
try:
    from ._core import *  # noqa: F401,F403 (the bindings' names, each with its docstring)
    HAVE_BINDINGS = True
    from .study_processes import run_study  # noqa: F401
    from .worst_case_search import run_search  # noqa: F401
except ModuleNotFoundError as _missing:
    if _missing.name != __name__ + "._core":
        raise  # the module is there but needs something missing: say so
    HAVE_BINDINGS = False
