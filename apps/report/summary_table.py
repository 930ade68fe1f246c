"""The report's first table: the summary `stewartlab info` and `stewartlab study` print
(apps/stewartlab/study_summary.cpp), cell for cell in the same text, from the same file.

Per controller: its law, ok runs of all, the failure rate in % with its exact (Clopper-Pearson)
95 % interval, the medians over the ok runs of ITSE per axis, of the final error (max |e| over
the final window and the axes) and of the peak force (max over the legs), the median wall time of
every run, and the failed runs by status; then, for a study with [requirements], each
requirement's pass rate per controller with its worst margin. python.summary compares these
cells with `info`'s."""
import numpy as np

import stewartlab.stats as st
from statistics_section import AXES, ITSE_UNITS

HEADER = (["controller", "law", "ok/runs", "failed % (95% CI)"]
          + [f"ITSE {a} ({u})" for a, u in zip(AXES, ITSE_UNITS)]
          + ["final |e|max (m, rad)", "peak force (N)", "wall s", "failed runs"])


def median_text(values):
    """The median of the values that are not NaN in printf's %.3g, '-' when there is none."""
    values = np.asarray(values, dtype=float)
    values = values[~np.isnan(values)]
    return f"{np.median(values):.3g}" if values.size else "-"


def rate_text(count, runs):
    """'k/n in % (its exact 95 % interval)', '-' for no run."""
    if runs == 0:
        return "-"
    low, high = st.exact_interval(count, runs)
    digits = 0 if count in (0, runs) else 1
    return f"{100 * count / runs:.{digits}f} ({100 * low:.1f}-{100 * high:.1f})"


def summary_row(results, controller, name):
    """One controller's cells; `name` is how the report shows it."""
    status = results.status(controller)
    ok = status == "ok"
    runs, failures = status.size, int((~ok).sum())
    codes = {label: code for code, label in results.status_names[controller].items()}
    by_status = ", ".join(f"{int((status == s).sum())} {s}"
                          for s in sorted(set(status[~ok]), key=lambda s: codes.get(s, 0)))
    itse = results.metric(controller, "itse")[ok]
    final = results.metric(controller, "max_abs_error_final")[ok]
    peak = results.metric(controller, "peak_force")[ok]
    return ([name, results.laws[controller], f"{runs - failures}/{runs}",
             rate_text(failures, runs)]
            + [median_text(itse[:, k]) for k in range(6)]
            + [median_text(final.max(axis=1)), median_text(peak.max(axis=1)),
               median_text(results.metric(controller, "wall_time")), by_status or "none"])


def summary_rows(results, controllers, label):
    return [summary_row(results, c, label(c)) for c in controllers]


REQUIREMENT_HEADER = ["controller", "requirement", "pass/runs", "pass % (95% CI)",
                      "worst margin", "units", "worst trial"]


def requirement_rows(results, controllers, label):
    """Per controller and requirement ([requirements]): the runs that met it (margin >= 0, a
    run cut short none), the pass rate with its exact 95 % interval, the worst (smallest) margin
    and the first trial that gave it; [] for a study without requirements."""
    rows = []
    for c in controllers:
        margins = results.metric(c, "requirement_margin") if results.requirements else None
        for k, (name, units) in enumerate(results.requirements.items()):
            m = margins[:, k]
            passed = int((m >= 0).sum())
            worst = int(np.argmin(m))
            rows.append([label(c), name, f"{passed}/{m.size}", rate_text(passed, m.size),
                         f"{m[worst]:.3g}", units, str(results.trial_ids[worst])])
    return rows
