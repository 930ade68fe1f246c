"""A swept law against a reference law on the same trials: per sweep variant, the paired ratio
(variant / reference) of accuracy and force metrics with bootstrap 95 % intervals, and the win
rate (stewartlab.stats.paired_comparison).

    import stewartlab.results as sr, stewartlab.sweep_ratios as swr
    table = swr.variant_ratios(sr.open("results/paper-rn-gains.h5"), "robust_nonlinear",
                               "tsmc_prototype")
    swr.smallest_match(table, "lambda", "final_error")

or, from the shell, the Markdown table of docs/validation/paper-rn-gains.md:

    python3 -m stewartlab.sweep_ratios results/paper-rn-gains.h5 --base robust_nonlinear \
        --reference tsmc_prototype

A ratio below 1 means the variant is better (lower) than the reference: for the error metrics
more accurate, for the force metrics cheaper. Runs that did not end ok are left out pairwise.
"""
import argparse
import sys

import numpy as np
import pandas as pd

import stewartlab.results as sr
import stewartlab.stats as st

# (name, label with units, per-run value from the run's metrics). Accuracy first, then cost.
ACCURACY = [
    ("final_error", "final max |e| X,Y,Z (m)",
     lambda r, c: r.metric(c, "max_abs_error_final")[:, :3].max(axis=1)),
    ("itse", "ITSE X+Y+Z (m² s)", lambda r, c: r.metric(c, "itse")[:, :3].sum(axis=1)),
]
FORCE_COST = [
    ("peak_force", "peak force, max over legs (N)",
     lambda r, c: r.metric(c, "peak_force").max(axis=1)),
    ("rms_force", "RMS force, max over legs (N)",
     lambda r, c: r.metric(c, "rms_force").max(axis=1)),
    ("chattering", "chattering, sum over legs (N)",
     lambda r, c: r.metric(c, "chattering").sum(axis=1)),
]
METRICS = ACCURACY + FORCE_COST
ACCURACY_NAMES = {name for name, _, _ in ACCURACY}


def _ok_values(results, controller, value):
    return np.where(results.status(controller) == "ok", value(results, controller), np.nan)


def variants_of(results, base):
    """controller -> {short key: value} for every sweep variant of `base`, in file order; the
    short key drops `controllers.BASE.` (plant and sensor keys stay whole)."""
    own = f"controllers.{base}."
    out = {}
    for row in results.sweeps[results.sweeps["base_controller"] == base].itertuples():
        key = row.key[len(own):] if row.key.startswith(own) else row.key
        out.setdefault(row.controller, {})[key] = row.value
    return out


def variant_ratios(results, base, reference, seed=0):
    """One row per sweep variant of `base`: its swept values, then for each metric of METRICS
    `<metric>_median`, `<metric>_low`, `<metric>_high` (the paired ratio variant / reference
    with its bootstrap 95 % interval) and for the accuracy metrics `<metric>_win` (share of
    trials where the variant is strictly lower), plus `pairs` (trials where both ran ok)."""
    variants = variants_of(results, base)
    if not variants:
        raise sr.InputError(f"{results.path}: no sweep variants of controller {base} (swept "
                            f"bases: {sorted(set(results.sweeps['base_controller'])) or 'none'})")
    if reference not in results.controllers:
        raise sr.InputError(f"{results.path}: no controller {reference} (it has: "
                            f"{', '.join(results.controllers)})")
    references = {name: _ok_values(results, reference, value) for name, _, value in METRICS}
    rows = []
    for controller, values in variants.items():
        row = {"controller": controller, **values}
        for name, _, value in METRICS:
            c = st.paired_comparison(_ok_values(results, controller, value), references[name],
                                     seed=seed)
            row.update({f"{name}_median": c["ratio_median"], f"{name}_low": c["ratio_low"],
                        f"{name}_high": c["ratio_high"]})
            if name in ACCURACY_NAMES:
                row[f"{name}_win"] = c["win_rate"]
            row["pairs"] = c["pairs"]
        rows.append(row)
    return pd.DataFrame(rows)


def smallest_match(table, key, metric):
    """The row with the smallest `key` whose `metric` ratio interval contains 1 or lies below it
    (the variant at least matches the reference), or None."""
    matching = table[table[f"{metric}_low"] <= 1.0].sort_values(key, kind="stable")
    return None if matching.empty else matching.iloc[0]


def _interval(row, name):
    return f"{row[f'{name}_median']:.3g} [{row[f'{name}_low']:.3g}, {row[f'{name}_high']:.3g}]"


def markdown(table, keys):
    """The table as Markdown: swept values, accuracy ratios with intervals and win rates, and
    the force-cost ratios' medians."""
    header = (list(keys) + [f"{label.replace('|', '&#124;')} ratio [95 %]"
                            for _, label, _ in ACCURACY]
              + ["win rate (final error)"] + [f"{name.replace('_', ' ')} ratio"
                                              for name, _, _ in FORCE_COST] + ["pairs"])
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for _, row in table.iterrows():
        cells = ([f"{row[k]:g}" for k in keys] + [_interval(row, n) for n, _, _ in ACCURACY]
                 + [f"{row['final_error_win']:.2f}"]
                 + [f"{row[f'{n}_median']:.3g}" for n, _, _ in FORCE_COST] + [str(row["pairs"])])
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="python3 -m stewartlab.sweep_ratios",
        description="Paired ratios of a swept law's variants to a reference law (Markdown).")
    parser.add_argument("file", help="results file (.h5) of a study with a [sweep]")
    parser.add_argument("--base", required=True, help="the swept controller, e.g. robust_nonlinear")
    parser.add_argument("--reference", required=True, help="the controller compared against")
    args = parser.parse_args(argv)

    def report():
        results = sr.open(args.file)
        table = variant_ratios(results, args.base, args.reference)
        keys = list(variants_of(results, args.base)[table["controller"][0]])
        print(markdown(table, keys))
        match = smallest_match(table, keys[0], "final_error")
        print()
        print(f"smallest {keys[0]} whose final-error ratio interval reaches 1: "
              + ("none" if match is None else f"{match[keys[0]]:g} ({match['controller']})"))
    return sr.run_on_file("python3 -m stewartlab.sweep_ratios", args.file, report)


if __name__ == "__main__":
    sys.exit(main())
