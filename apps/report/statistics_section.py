"""The report's statistics over many trials: ITSE per law and axis, paired comparisons against a
reference law, sensitivity to the drawn parameters (table and tornado plot) and ITSE's empirical
CDFs. The numbers come from the stewartlab.stats package; this module only lays them out."""
import html

import numpy as np

import stewartlab.figures as sf
import stewartlab.stats as st
from stewartlab.figures.statistics import ITSE_UNITS, sensitivity_tables
from stewartlab.figures.style import AXES
from stewartlab.figures.sweeps import fmt
from signal_figures import save

BOOTSTRAP_SEED = 0


def interval(value, low, high):
    return f"{fmt(value)} [{fmt(low)}, {fmt(high)}]"


def ok_itse(run):
    """ITSE (trials, 6) with NaN where the run did not end ok."""
    itse = np.array(run["itse"], dtype=float)
    itse[run["status"] != "ok"] = np.nan
    return itse


def describe_rows(runs, label):
    rows = []
    for controller, run in runs.items():
        itse = ok_itse(run)
        failed = int(np.sum(run["status"] != "ok"))
        failure = st.rate(failed, run["status"].size)
        for k, axis in enumerate(AXES):
            d = st.describe(itse[:, k])
            rows.append([label(controller), f"{axis} ({ITSE_UNITS[k]})", d["n"], fmt(d["median"]),
                         fmt(d["iqr"]), fmt(d["p05"]), fmt(d["p95"]),
                         interval(failure.value, failure.low, failure.high)])
    return rows


def paired_rows(runs, reference, label):
    rows = []
    base = ok_itse(runs[reference])
    for controller, run in runs.items():
        if controller == reference:
            continue
        itse = ok_itse(run)
        for k, axis in enumerate(AXES):
            p = st.paired_comparison(itse[:, k], base[:, k], seed=BOOTSTRAP_SEED)
            rows.append([label(controller), axis, p["pairs"],
                         interval(p["win_rate"], p["win_low"], p["win_high"]),
                         interval(p["ratio_median"], p["ratio_low"], p["ratio_high"]),
                         fmt(p["wilcoxon_p"])])
    return rows


def sensitivity_rows(tables, units, label):
    rows = []
    for controller, table in tables.items():
        for rank, (name, row) in enumerate(table.iterrows(), start=1):
            rows.append([label(controller), rank, f"{name} ({units.get(name, '')})",
                         fmt(row["spearman"]), fmt(row["spearman_p"]), fmt(row["prcc"])])
    return rows


def statistics_section(results, runs, params, units, reference, label, html_table, out_dir,
                       formats):
    """The HTML of the statistics and the figures it wrote, as (html, [(file, title)]).

    params: drawn parameter -> values over the trials (constant ones are left out here)."""
    varying = {n: v for n, v in params.items() if np.ptp(v) > 0}
    parts = ["<h2>ITSE over the trials (ok runs) and failure rate</h2>",
             html_table(["controller", "axis", "ok runs", "median", "IQR", "5th pct", "95th pct",
                         "failure rate [Wilson 95 %]"], describe_rows(runs, label))]
    if len(runs) > 1:
        parts += [f"<h2>Paired against {html.escape(label(reference))} (ITSE per axis, same "
                  "trials)</h2>",
                  "<p>Win: the law's ITSE is below the reference's. Ratio: law / reference, "
                  f"median with a bootstrap 95 % interval (seed {BOOTSTRAP_SEED}). p: two-sided "
                  "Wilcoxon signed-rank test.</p>",
                  html_table(["controller", "axis", "pairs", "win rate [Wilson 95 %]",
                              "median ratio [bootstrap 95 %]", "Wilcoxon p"],
                             paired_rows(runs, reference, label))]
    figures = []
    if varying:
        tables = sensitivity_tables(results, list(runs))
        parts += ["<h2>Sensitivity of ITSE summed over axes to the drawn parameters</h2>",
                  "<p>Ranked by |PRCC| (partial rank correlation); Spearman's ρ with its p-value "
                  "beside it.</p>",
                  html_table(["controller", "rank", "parameter", "Spearman ρ", "Spearman p",
                              "PRCC"], sensitivity_rows(tables, units, label))]
        figures.append((save(sf.sensitivity(results, list(runs), tables=tables), out_dir,
                             "sensitivity", formats),
                        "Sensitivity: PRCC of each drawn parameter with ITSE summed over axes "
                        "(red: raises ITSE, blue: lowers it)"))
    figures.append((save(sf.itse_ecdf(results, list(runs)), out_dir, "itse-ecdf", formats),
                    "Empirical CDFs of ITSE per axis (ok runs)"))
    return "".join(parts), figures
