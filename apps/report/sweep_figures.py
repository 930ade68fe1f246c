"""The report's sweep section: each metric against each swept value (one figure per base
controller), the Pareto fronts of ITSE against peak force and against chattering, and each base
controller's variants as paired ratios to the reference law (stewartlab.sweep_ratios).

Sweep variants are the controllers whose /runs group names a base_controller with its swept
keys and values (stewartlab.results' `sweeps`). A variant's point is its median over the ok
runs, with the interquartile range as error bar; the failure rate carries its Wilson 95 %
interval. With several swept keys, a key's panel draws one line per combination of the others.
"""
import os

import matplotlib.pyplot as plt
import numpy as np

import stewartlab.stats as st
import stewartlab.sweep_ratios as swr
from figure_layout import legend_below
from statistics_section import fmt

# (name, label with units, per-run value from the run's metrics)
SWEEP_METRICS = [
    ("itse_position", "ITSE X+Y+Z (m² s)", lambda r: r["itse"][:, :3].sum(axis=1)),
    ("itse_orientation", "ITSE α+β+γ (rad² s)", lambda r: r["itse"][:, 3:].sum(axis=1)),
    ("final_error", "final max |e| X,Y,Z (m)", lambda r: r["max_abs_error_final"][:, :3].max(axis=1)),
    ("peak_force", "peak force, max over legs (N)", lambda r: r["peak_force"].max(axis=1)),
    ("chattering", "chattering, sum over legs (N)", lambda r: r["chattering"].sum(axis=1)),
    ("settling_time", "settling time, max over axes (s)",
     lambda r: r["settling_time"].max(axis=1)),
]


def summaries(runs):
    """controller -> metric -> (median, q25, q75) over ok runs, plus failure (rate, low, high)."""
    out = {}
    for controller, run in runs.items():
        ok = run["status"] == "ok"
        row = {}
        for name, _, value in SWEEP_METRICS:
            d = st.describe(np.where(ok, value(run), np.nan))
            row[name] = (d["median"], d["q25"], d["q75"])
        failure = st.rate(int((~ok).sum()), ok.size)
        row["failure"] = (failure.value, failure.low, failure.high)
        out[controller] = row
    return out


def log_scale_suits(values):
    values = np.asarray(values, dtype=float)
    return values.size > 1 and np.all(values > 0) and values.max() / values.min() > 20


def plot_base(base, variants, stats, out_path, label):
    """variants: controller -> {key: value}. One column per swept key, one row per metric."""
    keys = sorted({k for v in variants.values() for k in v})
    rows = SWEEP_METRICS + [("failure", "failure rate (1)", None)]
    fig, axes = plt.subplots(len(rows), len(keys), figsize=(4.6 * len(keys) + 2.2,
                                                            2.1 * len(rows) + 1),
                             squeeze=False, sharex="col")
    for j, key in enumerate(keys):
        others = [k for k in keys if k != key]
        groups = {}
        for controller, values in variants.items():
            if key in values:
                rest = tuple((k, values.get(k)) for k in others)
                groups.setdefault(rest, []).append((values[key], controller))
        # Lines in numeric order of the other keys' values (so colours follow the values).
        by_values = sorted(groups.items(),
                           key=lambda x: [(k, -np.inf if v is None else v) for k, v in x[0]])
        for g, (rest, points) in enumerate(by_values):
            points.sort()
            x = np.array([p[0] for p in points])
            name = ", ".join(f"{k}={fmt(v)}" for k, v in rest if v is not None) or None
            for i, (metric, ylabel, _) in enumerate(rows):
                ax = axes[i, j]
                y = np.array([stats[c][metric] for _, c in points])
                ax.errorbar(x, y[:, 0], yerr=np.abs(y[:, 1:].T - y[:, 0]), marker="o",
                            capsize=3, color=plt.cm.tab10(g % 10), label=name if i == 0 else None)
                ax.set_ylabel(ylabel, fontsize=8)
                ax.grid(True, alpha=0.3)
                if metric != "failure" and log_scale_suits(y[:, 0][np.isfinite(y[:, 0])]):
                    ax.set_yscale("log")
            if log_scale_suits(x):
                axes[-1, j].set_xscale("log")
        axes[-1, j].set_xlabel(f"{key} (swept)")
        if any(rest for rest in groups):  # the lines: the other keys' values
            axes[0, j].legend(loc="lower left", bbox_to_anchor=(0, 1.02), fontsize=8,
                              frameon=False, ncol=3)
    fig.suptitle(f"Sweep of {label(base)}: medians of ok runs, bars the IQR (failure rate: "
                 "Wilson 95 %)", y=0.995)
    fig.tight_layout(rect=(0, 0, 1, 0.955))  # room above for the lines' legends
    fig.savefig(out_path, dpi=100)
    plt.close(fig)


def short_name(controller, variants):
    values = variants.get(controller)
    return controller if not values else ", ".join(f"{k}={fmt(v)}" for k, v in values.items())


def set_scales(ax, x, y):
    for axis, values in (("x", x), ("y", y)):
        if log_scale_suits(values[np.isfinite(values)]):
            getattr(ax, f"set_{axis}scale")("log")


def label_front(ax, x, y, names, near_px=30):
    """Names the points of a Pareto front: points closer than `near_px` on the page share one
    label (a list), each label leans towards the middle of the axes so that it stays inside,
    and labels are left out of tight_layout (they must not shrink the panels)."""
    ax.autoscale_view()
    page = ax.transData.transform(np.column_stack([x, y]))
    groups = []  # [anchor point on the page, its data point, names]
    for k in np.argsort(-page[:, 1]):
        for g in groups:
            if np.hypot(*(page[k] - g[0])) < near_px:
                g[2].append(names[k])
                break
        else:
            groups.append([page[k], (x[k], y[k]), [names[k]]])
    for anchor, point, members in groups:
        right = ax.transAxes.inverted().transform(anchor)[0] > 0.6
        note = ax.annotate("\n".join(members), point, fontsize=7, va="bottom",
                           ha="right" if right else "left",
                           xytext=(-6 if right else 6, 6), textcoords="offset points")
        note.set_in_layout(False)


def plot_pareto(runs, stats, bases, variants, out_path, label):
    controllers = list(runs)
    itse = np.array([stats[c]["itse_position"][0] for c in controllers])
    fig, axes = plt.subplots(1, 2, figsize=(13, 5.2))
    families = sorted(set(bases.get(c, c) for c in controllers))
    colour = {b: plt.cm.tab10(k % 10) for k, b in enumerate(families)}
    for ax, (metric, xlabel) in zip(axes, [("peak_force", "peak force, max over legs (N)"),
                                           ("chattering", "chattering, sum over legs (N)")]):
        cost = np.array([stats[c][metric][0] for c in controllers])
        front = st.pareto_front(cost, itse)
        for b in families:
            mine = np.array([bases.get(c, c) == b for c in controllers])
            ax.scatter(cost[mine], itse[mine], color=colour[b], s=28,
                       label=label(b) + ("" if b in bases.values() else " (not swept)"))
        order = np.flatnonzero(front)[np.argsort(cost[front])]
        ax.step(cost[order], itse[order], where="post", color="k", linewidth=1,
                label="Pareto front")
        ax.scatter(cost[order], itse[order], facecolors="none", edgecolors="k", s=80)
        set_scales(ax, cost, itse)
        label_front(ax, cost[order], itse[order],
                    [short_name(controllers[k], variants) for k in order])
        ax.set_xlabel(xlabel)
        ax.set_ylabel("ITSE X+Y+Z (m² s)")
        ax.grid(True, which="both", alpha=0.3)
        ax.set_title(f"ITSE against {metric.replace('_', ' ')} (medians of ok runs)")
    bottom = legend_below(fig, *axes[0].get_legend_handles_labels())
    fig.tight_layout(rect=(0, bottom, 1, 1))
    fig.savefig(out_path, dpi=110)
    plt.close(fig)


def plot_ratios(table, keys, reference, out_path, label):
    """The accuracy ratios variant / reference against the first swept key, one line per value
    of the other keys, the band the bootstrap 95 % interval; 1 is the reference's accuracy."""
    key, others = keys[0], keys[1:]
    fig, axes = plt.subplots(1, len(swr.ACCURACY), figsize=(10, 3.8), squeeze=False)
    groups = list(table.groupby(others[0] if len(others) == 1 else others, sort=True)
                  if others else [((), table)])
    for g, (rest, rows) in enumerate(groups):
        rest = rest if isinstance(rest, tuple) else (rest,)
        rows = rows.sort_values(key)
        name = ", ".join(f"{k} = {fmt(v)}" for k, v in zip(others, rest)) or None
        colour = plt.cm.viridis(g / max(1, len(groups) - 1) * 0.85)
        for ax, (metric, ylabel, _) in zip(axes[0], swr.ACCURACY):
            ax.plot(rows[key], rows[f"{metric}_median"], marker="o", color=colour, label=name)
            ax.fill_between(rows[key], rows[f"{metric}_low"], rows[f"{metric}_high"],
                            color=colour, alpha=0.2, linewidth=0)
    for i, (ax, (metric, ylabel, _)) in enumerate(zip(axes[0], swr.ACCURACY)):
        ax.axhline(1.0, color="black", linestyle="--", linewidth=1,
                   label=f"{label(reference)} (ratio 1)" if i == 0 else None)
        ax.set_yscale("log")
        if log_scale_suits(table[key]):
            ax.set_xscale("log")
        ax.set_xlabel(f"{key} (swept)")
        ax.set_ylabel(f"ratio to {label(reference)}")
        ax.set_title(ylabel.split(" (")[0], fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
    bottom = legend_below(fig, *axes[0, 0].get_legend_handles_labels())
    fig.tight_layout(rect=(0, bottom, 1, 1))
    fig.savefig(out_path, dpi=110)
    plt.close(fig)


def ratio_figures(results, runs, bases, reference, out_dir, label):
    """One ratio figure per base controller (not the reference), as [(file, title)]."""
    figures = []
    for base in dict.fromkeys(bases.values()):
        if base == reference or reference not in runs:
            continue
        table = swr.variant_ratios(results, base, reference)
        table = table[table["controller"].isin(list(runs))]
        if table.empty:
            continue
        keys = list(swr.variants_of(results, base)[table["controller"].iloc[0]])
        name = f"ratios-{''.join(ch if ch.isalnum() or ch in '-_' else '_' for ch in base)}.png"
        plot_ratios(table, keys, reference, os.path.join(out_dir, name), label)
        figures.append((name, f"{label(base)}'s variants against {label(reference)}: paired "
                              "median ratios of accuracy (bands: bootstrap 95 %; below 1: "
                              "more accurate)"))
    return figures


def sweep_section(results, runs, out_dir, html_table, label, reference):
    """The HTML and figures of a sweep file's section, as (html, [(file, title)])."""
    sweeps = results.sweeps[results.sweeps["controller"].isin(list(runs))]
    variants, bases = {}, {}
    for row in sweeps.itertuples():
        own = f"controllers.{row.base_controller}."
        key = row.key[len(own):] if row.key.startswith(own) else row.key
        variants.setdefault(row.controller, {})[key] = row.value
        bases[row.controller] = row.base_controller
    stats = summaries(runs)
    figures = []
    for base in dict.fromkeys(bases.values()):
        mine = {c: v for c, v in variants.items() if bases[c] == base}
        name = f"sweep-{''.join(ch if ch.isalnum() or ch in '-_' else '_' for ch in base)}.png"
        plot_base(base, mine, stats, os.path.join(out_dir, name), label)
        figures.append((name, f"Sweep of {label(base)}: each metric against each swept value"))
    plot_pareto(runs, stats, bases, variants, os.path.join(out_dir, "pareto.png"), label)
    figures.append(("pareto.png", "Pareto fronts: ITSE against peak force and chattering"))
    figures += ratio_figures(results, runs, bases, reference, out_dir, label)
    header = (["controller", "base", "swept values"] + [t for _, t, _ in SWEEP_METRICS]
              + ["failure rate [Wilson 95 %]"])
    rows = []
    for c in runs:
        s = stats[c]
        rows.append([c, label(bases.get(c, "–")), short_name(c, variants) if c in variants
                     else "–"] + [fmt(s[m][0]) for m, _, _ in SWEEP_METRICS]
                    + [f"{fmt(s['failure'][0])} [{fmt(s['failure'][1])}, "
                       f"{fmt(s['failure'][2])}]"])
    return ("<h2>Sweep: medians of ok runs per controller</h2>" + html_table(header, rows),
            figures)
