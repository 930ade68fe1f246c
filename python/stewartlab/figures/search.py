"""Figures of a worst-case search's file (stewartlab.search): the objective of every evaluation
in the order the search ran them with the running worst (convergence), and the worst
evaluation's signals beside another kept evaluation's (a reference: the box's centre, or the
evaluation the caller chose)."""
import textwrap

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.ticker import MaxNLocator
from scipy.ndimage import uniform_filter1d

from stewartlab.figures.layout import legend_below, title_above
from stewartlab.figures.signals import FORCE_SMOOTHING, pulse_window, signal
from stewartlab.figures.style import AXIS_SYMBOLS, AXIS_UNITS, TWO_COLUMN, label_of

WORST_COLOUR = "#D55E00"      # vermilion (Okabe and Ito)
REFERENCE_COLOUR = "#0072B2"  # blue


def objective_label(search):
    """The objective as an axis label, with its units."""
    if search.requirement:
        return f"margin of requirement {search.objective} ({search.units})"
    return f"{search.objective} ({search.units})"


def convergence(results, search, labels=None, width=TWO_COLUMN, title=None):
    """The objective of each evaluation (dots, in trial order) and the worst so far (a step
    line), runs cut short as red crosses at the worst edge of the others, the worst ringed; a
    requirement's margin with its violation line at 0 when 0 is near the values (else a note
    saying on which side they all are). The artists carry gids ('evaluations', 'running worst') that
    tests read the data of. Returns the Matplotlib figure."""
    fig, ax = plt.subplots(figsize=(width, 0.42 * width))
    x = search.trial_ids
    ax.plot(x[search.ok], search.values[search.ok], "o", color=REFERENCE_COLOUR, markersize=4,
            label="evaluation", gid="evaluations")
    ax.step(x, search.running_worst(), where="post", color=WORST_COLOUR, linewidth=1.5,
            label="worst so far (ok runs)", gid="running worst")
    finite = search.values[search.ok]
    # Runs cut short sit at the worst edge of the ok values (they have no value of their own).
    edge = (finite.min() if search.requirement else finite.max()) if finite.size else 0.0
    if not search.ok.all():
        ax.plot(x[~search.ok], np.full(int((~search.ok).sum()), edge), "x", color="red",
                markersize=7, label="run cut short (the worst there is)")
    worst = search.worst
    ax.plot(x[worst], search.values[worst] if search.ok[worst] else edge, "o", markersize=11,
            markerfacecolor="none", markeredgecolor="black",
            label=f"worst: trial {int(x[worst])}" + ("" if search.ok[worst] else " (cut short)"))
    if search.requirement and finite.size:
        low, high = finite.min(), finite.max()
        pad = 0.1 * (high - low) or 0.1 * abs(low) or 1.0
        if low - pad <= 0.0 <= high + pad:
            ax.axhline(0.0, color="black", linewidth=0.8, linestyle="--",
                       label="margin 0 (violated below)")
        else:  # the line would squash the values into a band: said in the legend instead
            verdict = "every ok evaluation violates it (margins < 0)" if high < 0 else \
                "every ok evaluation meets it (margins > 0)"
            ax.plot([], [], " ", label=verdict)
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_xlabel("evaluation (trial id, in the order the search ran them)")
    ax.set_ylabel(objective_label(search))
    ax.grid(True, alpha=0.3)
    bottom = legend_below(fig, *ax.get_legend_handles_labels())
    if title is None:
        what = (f"requirement {search.objective}'s margin" if search.requirement
                else search.objective)
        title = textwrap.fill(f"{label_of(search.controller, labels)}: {what} per evaluation "
                              f"({search.method}, {x.size} of a budget of {search.budget})",
                              int(width * 72 / (0.6 * 10)))
    top_edge = title_above(fig, title)
    fig.tight_layout(rect=(0, bottom, 1, top_edge))
    return fig


def worst_beside_reference(results, search, worst_trial, reference_trial, names,
                           width=TWO_COLUMN, title=None, worst_results=None):
    """The worst evaluation's tracking errors per axis and largest leg force |f| over the legs
    (its moving average bold over the raw trace, as in `forces`) beside a reference
    evaluation's (both kept trials of the search's controller), the force pulse shaded (and
    named in the title, when the runs have one).
    names: (worst's legend text, reference's). worst_results: the results file that keeps the
    worst's signals as its trial worst_trial, when not `results` (a replay of the evaluation,
    whose one trial is 0). Returns the Matplotlib figure."""
    fig = plt.figure(figsize=(width, 0.95 * width))
    grid = fig.add_gridspec(4, 2)
    panels = [fig.add_subplot(grid[k % 3, k // 3]) for k in range(6)]
    force_ax = fig.add_subplot(grid[3, :])
    window, handles = None, []
    # The worst drawn last, over the reference; listed first in the legend.
    for source, trial, name, colour, style in (
            (results, reference_trial, names[1], REFERENCE_COLOUR, "--"),
            (worst_results or results, worst_trial, names[0], WORST_COLOUR, "-")):
        signals = source.timeseries(trial, [search.controller])
        window = window or pulse_window(signals)
        t, e = signal(signals, search.controller, "e")
        for k, ax in enumerate(panels):
            (line,) = ax.plot(t, e[:, k], color=colour, linestyle=style)
        handles.insert(0, line)
        t, force = signal(signals, search.controller, "force")
        largest = np.abs(force).max(axis=1) / 1e3
        period = float(np.median(np.diff(t))) if t.size > 1 else 1.0
        force_ax.plot(t, largest, color=colour, alpha=0.25, linewidth=0.4)
        force_ax.plot(t, uniform_filter1d(largest, max(1, int(round(FORCE_SMOOTHING / period))),
                                          mode="nearest"), color=colour, linestyle=style)
    for k, ax in enumerate(panels):
        ax.set_ylabel(f"e$_{{{AXIS_SYMBOLS[k]}}}$ ({AXIS_UNITS[k]})")
        ax.grid(True, alpha=0.3)
        ax.tick_params(labelbottom=k % 3 == 2)  # times under each column's last panel
    for ax in [*panels, force_ax]:
        if window:
            ax.axvspan(*window, color="0.88", zorder=0, linewidth=0)
    for ax in panels[1:]:
        ax.sharex(panels[0])
    force_ax.sharex(panels[0])
    force_ax.set_ylabel("max over legs |f| (kN)")
    force_ax.set_title("largest leg force: moving average bold, raw trace faint", loc="left")
    force_ax.set_xlabel("t (s)")
    force_ax.grid(True, alpha=0.3)
    bottom = legend_below(fig, handles, list(names))
    top = title_above(fig, f"{title} (grey: force pulse)" if title and window else title)
    fig.tight_layout(rect=(0, bottom, 1, top), h_pad=0.4, w_pad=0.8)
    return fig
