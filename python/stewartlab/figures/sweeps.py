"""Figures of a sweep: each metric against each swept value (`sweep`, one figure per base
controller), the Pareto fronts of ITSE against peak force and against chattering (`pareto`), and
a base controller's variants as paired ratios to a reference law (`ratios`,
stewartlab.sweep_ratios). A variant's point is its median over the ok runs with the
interquartile range as error bar; the failure rate carries its Wilson 95 % interval. With
several swept keys, a key's panel draws one line per combination of the others."""
import matplotlib.pyplot as plt
import numpy as np

import stewartlab.stats as st
import stewartlab.sweep_ratios as swr
from stewartlab.figures.layout import legend_below
from stewartlab.figures.style import TWO_COLUMN, label_of, looks


def fmt(value):
    return "–" if value is None or not np.isfinite(value) else f"{value:.3g}"


def run_table(results, controllers):
    """controller -> metric -> array over the whole trials, with 'status' decoded ('ok', ...)."""
    return {c: {**{name: results.metric(c, name) for name in results.metric_names(c)},
                "status": results.status(c)} for c in controllers}


def variants(results, controllers):
    """(controller -> {short key: value}, controller -> base) of the sweep variants among
    `controllers`."""
    values, bases = {}, {}
    for base in dict.fromkeys(results.sweeps["base_controller"]):
        for controller, keys in swr.variants_of(results, base).items():
            if controller in controllers:
                values[controller], bases[controller] = keys, base
    return values, bases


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


def sweep(results, base, controllers=None, labels=None, width=TWO_COLUMN, metrics=None):
    """Each metric (rows) against each swept key of `base` (columns), medians of the ok runs
    with the IQR as bars, one line per value of the other keys; the failure rate last."""
    controllers = list(controllers or results.controllers)
    values, bases = variants(results, controllers)
    mine = {c: v for c, v in values.items() if bases[c] == base}
    if not mine:
        raise ValueError(f"{results.path}: no sweep variants of {base}")
    stats = summaries(run_table(results, list(mine)))
    keys = sorted({k for v in mine.values() for k in v})
    chosen = [m for m in SWEEP_METRICS if metrics is None or m[0] in metrics]
    rows = chosen + [("failure", "failure rate", None)]
    panel_width = width / len(keys)
    fig, axes = plt.subplots(len(rows), len(keys), squeeze=False, sharex="col",
                             figsize=(width, len(rows) * min(0.55 * panel_width, 1.9) + 0.9))
    legends = []
    for j, key in enumerate(keys):
        others = [k for k in keys if k != key]
        groups = {}
        for controller, point in mine.items():
            if key in point:
                rest = tuple((k, point.get(k)) for k in others)
                groups.setdefault(rest, []).append((point[key], controller))
        # Lines in numeric order of the other keys' values (so colours follow the values).
        by_values = sorted(groups.items(),
                           key=lambda x: [(k, -np.inf if v is None else v) for k, v in x[0]])
        for g, (rest, points) in enumerate(by_values):
            points.sort()
            x = np.array([p[0] for p in points])
            name = ", ".join(f"{k} = {fmt(v)}" for k, v in rest if v is not None) or None
            colour = plt.cm.viridis(g / max(1, len(by_values) - 1) * 0.85)
            for i, (metric, ylabel, _) in enumerate(rows):
                ax = axes[i, j]
                y = np.array([stats[c][metric] for _, c in points])
                ax.errorbar(x, y[:, 0], yerr=np.abs(y[:, 1:].T - y[:, 0]), marker="o",
                            markersize=3, capsize=2, color=colour,
                            label=name if i == 0 else None)
                if j == 0:
                    ax.set_ylabel(ylabel)
                ax.grid(True, alpha=0.3)
                if metric != "failure" and log_scale_suits(y[:, 0][np.isfinite(y[:, 0])]):
                    ax.set_yscale("log")
            if log_scale_suits(x):
                axes[-1, j].set_xscale("log")
        axes[-1, j].set_xlabel(f"{key} (swept)")
        axes[0, j].set_title(label_of(base, labels) if j == 0 else "", loc="left")
        if any(rest for rest in groups):
            legends.append(axes[0, j].get_legend_handles_labels())
    handles = [h for hs, _ in legends for h in hs]
    names = [n for _, ns in legends for n in ns]
    bottom = legend_below(fig, handles, names)
    fig.tight_layout(rect=(0, bottom, 1, 1))
    return fig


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


def pareto(results, controllers=None, labels=None, width=TWO_COLUMN):
    """ITSE X+Y+Z against peak force and against chattering (medians of the ok runs), every
    controller a point coloured by its base law, the Pareto front drawn and its points named."""
    controllers = list(controllers or results.controllers)
    values, bases = variants(results, controllers)
    stats = summaries(run_table(results, controllers))
    itse = np.array([stats[c]["itse_position"][0] for c in controllers])
    fig, axes = plt.subplots(1, 2, figsize=(width, 0.5 * width))
    families = list(dict.fromkeys(bases.get(c, c) for c in controllers))
    look = looks(families)
    for ax, (metric, xlabel) in zip(axes, [("peak_force", "peak force, max over legs (N)"),
                                           ("chattering", "chattering, sum over legs (N)")]):
        cost = np.array([stats[c][metric][0] for c in controllers])
        front = st.pareto_front(cost, itse)
        for b in families:
            mine = np.array([bases.get(c, c) == b for c in controllers])
            ax.scatter(cost[mine], itse[mine], color=look[b]["color"], marker=look[b]["marker"],
                       s=18, label=label_of(b, labels)
                       + ("" if b in bases.values() else " (not swept)"))
        order = np.flatnonzero(front)[np.argsort(cost[front])]
        ax.step(cost[order], itse[order], where="post", color="k", linewidth=0.8,
                label="Pareto front")
        ax.scatter(cost[order], itse[order], facecolors="none", edgecolors="k", s=50)
        set_scales(ax, cost, itse)
        label_front(ax, cost[order], itse[order],
                    [short_name(controllers[k], values) for k in order])
        ax.set_xlabel(xlabel)
        ax.set_ylabel("ITSE X+Y+Z (m² s)")
        ax.grid(True, which="both", alpha=0.3)
    bottom = legend_below(fig, *axes[0].get_legend_handles_labels())
    fig.tight_layout(rect=(0, bottom, 1, 1))
    return fig


def ratios(results, base, reference, labels=None, width=TWO_COLUMN):
    """The accuracy ratios variant / reference of `base`'s variants against the first swept
    key, one line per value of the other keys, the band the bootstrap 95 % interval; 1 is the
    reference's accuracy."""
    table = swr.variant_ratios(results, base, reference)
    keys = list(swr.variants_of(results, base)[table["controller"].iloc[0]])
    key, others = keys[0], keys[1:]
    fig, axes = plt.subplots(1, len(swr.ACCURACY), figsize=(width, 0.42 * width), squeeze=False)
    groups = list(table.groupby(others[0] if len(others) == 1 else others, sort=True)
                  if others else [((), table)])
    for g, (rest, rows) in enumerate(groups):
        rest = rest if isinstance(rest, tuple) else (rest,)
        rows = rows.sort_values(key)
        name = ", ".join(f"{k} = {fmt(v)}" for k, v in zip(others, rest)) or None
        colour = plt.cm.viridis(g / max(1, len(groups) - 1) * 0.85)
        for ax, (metric, _, _) in zip(axes[0], swr.ACCURACY):
            ax.plot(rows[key], rows[f"{metric}_median"], marker="o", markersize=3,
                    color=colour, label=name)
            ax.fill_between(rows[key], rows[f"{metric}_low"], rows[f"{metric}_high"],
                            color=colour, alpha=0.2, linewidth=0)
    for i, (ax, (metric, ylabel, _)) in enumerate(zip(axes[0], swr.ACCURACY)):
        ax.axhline(1.0, color="black", linestyle="--", linewidth=0.8,
                   label=f"{label_of(reference, labels)} (ratio 1)" if i == 0 else None)
        ax.set_yscale("log")
        if log_scale_suits(table[key]):
            ax.set_xscale("log")
        ax.set_xlabel(f"{key} (swept)")
        ax.set_title(ylabel.split(" (")[0], loc="left")
        ax.set_ylabel(f"ratio to {label_of(reference, labels)}")
        ax.grid(True, which="both", alpha=0.3)
    bottom = legend_below(fig, *axes[0, 0].get_legend_handles_labels())
    fig.tight_layout(rect=(0, bottom, 1, 1))
    return fig
