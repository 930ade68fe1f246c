"""Statistics of study results: what a researcher asks of a Monte Carlo study.

Every function takes plain NumPy arrays or pandas objects (one value per trial) and returns plain
numbers or a pandas DataFrame, so that it serves the report, a notebook and the study summary
alike. The numerics are SciPy's (binomial confidence intervals, bootstrap, Wilcoxon signed-rank,
Spearman); nothing here re-implements them. Bootstrap intervals are seeded: the same data and
seed give the same interval.
"""
from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import stats as sps


def _finite(values):
    values = np.asarray(values, dtype=float)
    return values[np.isfinite(values)]


def describe(values):
    """Median, interquartile range, 5th and 95th percentiles of the finite values.

    Returns a dict with n (finite values used), median, q25, q75, iqr, p05, p95 (NaN when none).
    """
    v = _finite(values)
    if v.size == 0:
        nan = float("nan")
        return {"n": 0, "median": nan, "q25": nan, "q75": nan, "iqr": nan, "p05": nan,
                "p95": nan}
    p05, q25, median, q75, p95 = np.percentile(v, [5, 25, 50, 75, 95])
    return {"n": int(v.size), "median": float(median), "q25": float(q25), "q75": float(q75),
            "iqr": float(q75 - q25), "p05": float(p05), "p95": float(p95)}


def _proportion_interval(successes, trials, confidence, method):
    """SciPy's interval of a proportion by `method`; (NaN, NaN) for zero trials: no run, no
    rate."""
    if trials == 0:
        return float("nan"), float("nan")
    ci = sps.binomtest(int(successes), int(trials)).proportion_ci(confidence_level=confidence,
                                                                 method=method)
    return float(ci.low), float(ci.high)


def wilson_interval(successes, trials, confidence=0.95):
    """The Wilson score interval of a proportion successes / trials, as (low, high)."""
    return _proportion_interval(successes, trials, confidence, "wilson")


def exact_interval(successes, trials, confidence=0.95):
    """The exact (Clopper-Pearson) interval of a proportion successes / trials, as (low, high):
    it covers at least `confidence` for any number of trials, a little wider than Wilson's.
    The command line's summary gives this one (Boost.Math's binomial bounds)."""
    return _proportion_interval(successes, trials, confidence, "exact")


@dataclass(frozen=True)
class Rate:
    """A proportion with its Wilson interval."""
    count: int
    total: int
    low: float
    high: float

    @property
    def value(self):
        return self.count / self.total if self.total else float("nan")


def rate(count, total, confidence=0.95):
    low, high = wilson_interval(count, total, confidence)
    return Rate(int(count), int(total), low, high)


def paired_comparison(law, reference, seed=0, confidence=0.95, n_resamples=9999):
    """A law against a reference law on the same trials (paired), for a metric where lower is
    better (ITSE, error, force).

    law, reference: one value per trial, aligned by trial; pairs with a non-finite value on either
    side (a failed run) are left out and counted in `pairs_dropped`.
    Returns a dict:
      pairs, pairs_dropped;
      win_rate, win_low, win_high: the share of trials where the law is strictly below the
        reference, with its Wilson interval;
      ratio_median, ratio_low, ratio_high: the median of law / reference over the pairs with a
        bootstrap percentile interval (seeded), NaN where a reference value is 0;
      wilcoxon_p: the two-sided Wilcoxon signed-rank p-value of law - reference (NaN with fewer
        than two non-zero differences).
    """
    law = np.asarray(law, dtype=float)
    reference = np.asarray(reference, dtype=float)
    if law.shape != reference.shape:
        raise ValueError(f"paired values differ in length: {law.shape} against {reference.shape}")
    keep = np.isfinite(law) & np.isfinite(reference)
    a, b = law[keep], reference[keep]
    out = {"pairs": int(a.size), "pairs_dropped": int(law.size - a.size)}
    wins = rate(int(np.sum(a < b)), a.size, confidence)
    out.update(win_rate=wins.value, win_low=wins.low, win_high=wins.high)

    nan = float("nan")
    with np.errstate(divide="ignore", invalid="ignore"):
        ratios = a / b
    ratios = ratios[np.isfinite(ratios)]
    out["ratio_median"] = float(np.median(ratios)) if ratios.size else nan
    out["ratio_low"] = out["ratio_high"] = nan
    if ratios.size >= 2 and np.ptp(ratios) > 0:
        boot = sps.bootstrap((ratios,), np.median, confidence_level=confidence,
                             n_resamples=n_resamples, method="percentile",
                             random_state=np.random.default_rng(seed))
        out["ratio_low"] = float(boot.confidence_interval.low)
        out["ratio_high"] = float(boot.confidence_interval.high)
    elif ratios.size:
        out["ratio_low"] = out["ratio_high"] = out["ratio_median"]

    differences = a - b
    out["wilcoxon_p"] = (float(sps.wilcoxon(differences).pvalue)
                         if np.count_nonzero(differences) >= 2 else nan)
    return out


def partial_rank_correlation(params, metric):
    """Partial rank correlation coefficients (PRCC) of each column of `params` with `metric`.

    Everything is rank-transformed; for each parameter, the ranks of it and of the metric are
    regressed on the ranks of the other parameters (least squares) and the residuals correlated.
    Constant parameters get NaN.
    """
    frame = pd.DataFrame(params).astype(float)
    y = np.asarray(metric, dtype=float)
    varying = [c for c in frame.columns if np.ptp(frame[c].to_numpy()) > 0]
    ranks = {c: sps.rankdata(frame[c].to_numpy()) for c in varying}
    y_rank = sps.rankdata(y)
    out = {}
    for c in frame.columns:
        if c not in ranks:
            out[c] = float("nan")
            continue
        others = [ranks[o] for o in varying if o != c]
        design = np.column_stack([np.ones(len(y))] + others)
        res_x = ranks[c] - design @ np.linalg.lstsq(design, ranks[c], rcond=None)[0]
        res_y = y_rank - design @ np.linalg.lstsq(design, y_rank, rcond=None)[0]
        out[c] = float(sps.pearsonr(res_x, res_y)[0]) if np.ptp(res_x) > 0 else float("nan")
    return out


def sensitivity(params, metric):
    """Which drawn parameters move a metric: Spearman's rho and the PRCC of each parameter,
    ranked by |PRCC| (largest first). Trials with a non-finite metric are left out.

    params: a DataFrame of drawn values, one row per trial, one column per parameter.
    metric: one value per trial, aligned with params' rows.
    Returns a DataFrame indexed by parameter with columns spearman, spearman_p, prcc.
    """
    frame = pd.DataFrame(params).astype(float).reset_index(drop=True)
    y = np.asarray(metric, dtype=float)
    keep = np.isfinite(y)
    frame, y = frame[keep].reset_index(drop=True), y[keep]
    rows = []
    prcc = partial_rank_correlation(frame, y) if len(y) > frame.shape[1] + 2 else {}
    for c in frame.columns:
        x = frame[c].to_numpy()
        if len(y) >= 3 and np.ptp(x) > 0:  # (no finite metric at all: NaN, not an error)
            rho, p = sps.spearmanr(x, y)
        else:
            rho, p = float("nan"), float("nan")
        rows.append({"parameter": c, "spearman": float(rho), "spearman_p": float(p),
                     "prcc": prcc.get(c, float("nan"))})
    table = pd.DataFrame(rows).set_index("parameter")
    order = table["prcc"].abs().fillna(-1).sort_values(ascending=False).index
    return table.loc[order]


def ecdf(values):
    """The empirical CDF of the finite values: (sorted values, cumulative fraction)."""
    v = np.sort(_finite(values))
    return v, np.arange(1, v.size + 1) / max(v.size, 1)


def pareto_front(cost_a, cost_b):
    """Which points are Pareto-optimal when both costs are to be minimised: a boolean mask,
    True where no other point is at least as good on both costs and better on one. Points with
    a non-finite cost are never on the front."""
    a = np.asarray(cost_a, dtype=float)
    b = np.asarray(cost_b, dtype=float)
    finite = np.isfinite(a) & np.isfinite(b)
    front = np.zeros(a.shape, dtype=bool)
    for i in np.flatnonzero(finite):
        dominated = finite & (a <= a[i]) & (b <= b[i]) & ((a < a[i]) | (b < b[i]))
        front[i] = not dominated.any()
    return front
