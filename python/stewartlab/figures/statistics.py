"""Figures over many trials: ITSE per axis (medians, with the paper's Table 1 when given), its
spread and its dependence on each drawn parameter, its empirical CDFs, and the sensitivity of
ITSE to the drawn parameters (PRCC, a tornado panel per controller in a grid). The numbers come
from stewartlab.stats."""
import math
import textwrap

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.ticker import NullFormatter

import stewartlab.stats as st
from stewartlab.figures.layout import legend_below
from stewartlab.figures.style import AXES, AXIS_SYMBOLS, TWO_COLUMN, label_of, looks

ITSE_UNITS = ["m² s"] * 3 + ["rad² s"] * 3


def ok_itse(results, controller):
    """ITSE (trials, 6) with NaN where the run did not end ok."""
    itse = np.array(results.metric(controller, "itse"), dtype=float)
    itse[results.status(controller) != "ok"] = np.nan
    return itse


def drawn_parameters(results):
    """The trials' drawn parameters that vary: name -> values."""
    return {name: results.trials[name].to_numpy() for name in results.trials.columns
            if name not in ("trial_id", "seed") and np.ptp(results.trials[name]) > 0}


def itse_bars(results, controllers=None, labels=None, paper_table=None, width=TWO_COLUMN):
    """Median ITSE over the ok runs per axis and controller (log scale); with `paper_table`
    (axis -> {law: ITSE}) the paper's values as black ticks."""
    controllers = list(controllers or results.controllers)
    look = looks(controllers)
    fig, grid = plt.subplots(2, 3, figsize=(width, 0.5 * width))
    axes = list(grid.flat)
    bar = 0.8 / len(controllers)
    for k, ax in enumerate(axes):
        for c, controller in enumerate(controllers):
            values = ok_itse(results, controller)[:, k]
            values = values[np.isfinite(values)]
            ax.bar(c * bar, np.median(values) if values.size else np.nan, bar,
                   color=look[controller]["color"], label=label_of(controller, labels),
                   hatch=None if look[controller]["linestyle"] == "-" else "//",
                   edgecolor="white", linewidth=0.3)
        if paper_table:
            marked = False
            for law in controllers:
                if law in paper_table.get(AXES[k], {}):
                    ax.plot(controllers.index(law) * bar, paper_table[AXES[k]][law], "k_",
                            markersize=12, markeredgewidth=2,
                            label=None if marked else "paper, Table 1")
                    marked = True
        ax.set_yscale("log")
        ax.set_title(AXIS_SYMBOLS[k])
        ax.set_xticks([])
        ax.grid(True, axis="y", alpha=0.3)
    grid[0, 0].set_ylabel("ITSE (m² s)")
    grid[1, 0].set_ylabel("ITSE (rad² s)")
    handles, names = [], []
    for ax in axes:  # the paper's tick may be on any panel
        for h, n in zip(*ax.get_legend_handles_labels()):
            if n not in names:
                handles.append(h)
                names.append(n)
    bottom = legend_below(fig, handles, names)
    fig.tight_layout(rect=(0, bottom, 1, 1))
    return fig


def robustness(results, controllers=None, labels=None, width=TWO_COLUMN):
    """ITSE X+Y+Z of the ok runs: its spread per controller, and against each drawn parameter
    (failed runs as red crosses at the top)."""
    controllers = list(controllers or results.controllers)
    varying = drawn_parameters(results)
    look = looks(controllers)
    panels = 1 + len(varying)
    columns = min(panels, 3)
    rows = math.ceil(panels / columns)
    fig, axes = plt.subplots(rows, columns, figsize=(width, 0.3 * width * rows + 0.8),
                             squeeze=False)
    flat = list(axes.flat)
    for ax in flat[panels:]:
        ax.set_visible(False)
    position = {c: results.metric(c, "itse")[:, :3].sum(axis=1) for c in controllers}
    ok = {c: results.status(c) == "ok" for c in controllers}
    finite = np.concatenate([v[np.isfinite(v)] for v in position.values()])
    top = finite.max() if finite.size else 1.0
    ax = flat[0]
    ax.boxplot([position[c][ok[c]] for c in controllers], labels=[str(k + 1) for k in
                                                                    range(len(controllers))])
    every = math.ceil(len(controllers) / 8)  # numbers that fit under a third of the width
    ax.set_xticks([k + 1 for k in range(0, len(controllers), every)])
    ax.set_yscale("log")
    ax.set_ylabel("ITSE X+Y+Z (m² s)")
    ax.set_xlabel("controller (as numbered below)")
    for ax, (name, values) in zip(flat[1:], varying.items()):
        for k, c in enumerate(controllers):
            ax.scatter(values[ok[c]], position[c][ok[c]], s=6, color=look[c]["color"],
                       marker=look[c]["marker"], label=f"{k + 1}: {label_of(c, labels)}")
            failed = ~ok[c]
            if failed.any():
                ax.scatter(values[failed], np.full(failed.sum(), top), marker="x", color="red")
        ax.set_yscale("log")
        ax.set_xlabel(f"{name} ({results.trial_units.get(name, '')})")
        if ax in axes[:, 0]:
            ax.set_ylabel("ITSE X+Y+Z (m² s)")
    source = flat[1] if varying else flat[0]
    handles, names = source.get_legend_handles_labels()
    bottom = legend_below(fig, handles, names)
    fig.tight_layout(rect=(0, bottom, 1, 1))
    return fig


def itse_ecdf(results, controllers=None, labels=None, width=TWO_COLUMN):
    """Empirical CDF of ITSE per axis over the ok runs, one panel per axis."""
    controllers = list(controllers or results.controllers)
    look = looks(controllers)
    fig, axes = plt.subplots(2, 3, figsize=(width, 0.62 * width))
    for k, ax in enumerate(axes.flat):
        for controller in controllers:
            x, y = st.ecdf(ok_itse(results, controller)[:, k])
            if x.size:
                style = look[controller]
                ax.step(x, y, where="post", color=style["color"], linestyle=style["linestyle"],
                        label=label_of(controller, labels))
        ax.set_xscale("log")
        ax.xaxis.set_minor_formatter(NullFormatter())  # minor labels overlap on narrow ranges
        ax.set_ylim(0, 1.02)
        ax.set_title(AXIS_SYMBOLS[k])
        ax.set_xlabel(f"ITSE ({ITSE_UNITS[k]})")
        if k % 3 == 0:
            ax.set_ylabel("ECDF of ok runs")
        ax.grid(True, which="both", alpha=0.3)
    bottom = legend_below(fig, *axes[0, 0].get_legend_handles_labels())
    fig.tight_layout(rect=(0, bottom, 1, 1))
    return fig


def sensitivity_tables(results, controllers=None):
    """controller -> stewartlab.stats.sensitivity of ITSE summed over the axes to the drawn
    parameters (empty dict when nothing varies)."""
    varying = drawn_parameters(results)
    if not varying:
        return {}
    params = pd.DataFrame(varying)
    return {c: st.sensitivity(params, ok_itse(results, c).sum(axis=1))
            for c in (controllers or results.controllers)}


def sensitivity(results, controllers=None, labels=None, width=TWO_COLUMN, columns=3,
                tables=None):
    """Tornado panels of each drawn parameter's PRCC with ITSE summed over the axes, one panel
    per controller in a grid of `columns` (red: raises ITSE, blue: lowers it). `tables`: the
    `sensitivity_tables` already computed for these controllers, if the caller has them."""
    tables = sensitivity_tables(results, controllers) if tables is None else tables
    if not tables:
        raise ValueError(f"{results.path}: no drawn parameter varies over the trials")
    count = len(tables)
    columns = min(columns, count)
    rows = math.ceil(count / columns)
    parameters = max(len(t) for t in tables.values())
    fig, axes = plt.subplots(rows, columns, squeeze=False, sharex=True,
                             figsize=(width, rows * (0.22 * parameters + 0.9) + 0.3))
    for ax in list(axes.flat)[count:]:
        ax.set_visible(False)
    for ax, (controller, table) in zip(axes.flat, tables.items()):
        order = table.iloc[::-1]  # largest |PRCC| on top
        values = np.nan_to_num(order["prcc"].to_numpy())
        ax.barh(list(order.index), values, color=["#D55E00" if v > 0 else "#0072B2"
                                                  for v in values])
        ax.axvline(0, color="k", linewidth=0.8)
        ax.set_xlim(-1, 1)
        ax.set_title(textwrap.fill(label_of(controller, labels),
                                   int(0.7 * width / columns * 72 / (0.6 * 8))), loc="left")
        ax.grid(True, axis="x", alpha=0.3)
        if np.isnan(order["prcc"].to_numpy()).all():  # PRCC needs more trials than parameters
            ax.text(0.5, 0.5, "too few ok trials", ha="center", va="center",
                    transform=ax.transAxes)
    for ax in axes[-1]:
        ax.set_xlabel("PRCC with ITSE")
    fig.tight_layout()
    return fig
