"""Figures of one kept trial's signals: the paper's Fig. 2 (tracking errors, one panel per axis,
every controller on each) and Fig. 3 (actuator forces, one row per controller, with a zoom
around the force pulse). Under chattering a force trace is a solid band: the panels draw its
moving average (FORCE_SMOOTHING) bold and the raw trace faint behind it."""
import re
import textwrap

import numpy as np
import matplotlib.pyplot as plt
from matplotlib import rcParams
from matplotlib.font_manager import FontProperties
from scipy.ndimage import uniform_filter1d

from stewartlab.figures.layout import legend_below, title_above
from stewartlab.figures.style import (AXES, AXIS_SYMBOLS, AXIS_UNITS, TWO_COLUMN, label_of,
                                      looks)

LEG_COLOURS = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9"]
PULSE_MARGIN = 0.3       # s shown on each side of the pulse in the zoom panels
FORCE_SMOOTHING = 0.025  # s: the moving average's window over the force traces


def kept_trial(results, trial):
    """The trial to draw: `trial`, or the first with signals."""
    if trial is None:
        if not results.timeseries_trials:
            raise ValueError(f"{results.path}: no trial's signals are kept")
        return results.timeseries_trials[0]
    return int(trial)


def signal(signals, controller, name):
    """(t, values (samples, columns)) of one controller's signal in a trial's frame
    (stewartlab.results' timeseries), up to the run's end."""
    run = signals[signals["controller"] == controller]
    own = re.compile(rf"{re.escape(name)}_(X|Y|Z|alpha|beta|gamma|leg\d)")
    columns = [c for c in run.columns if own.fullmatch(c)]
    return run["t"].to_numpy(), run[columns].to_numpy()


def pulse_window(signals):
    """(start, end) of the force pulse of a kept trial, from its stored signal, or None."""
    shared = signals[signals["controller"] == signals["controller"].iloc[0]]
    pulse = shared[[c for c in shared.columns if c.startswith("disturbance_")]].to_numpy()
    active = np.any(pulse != 0, axis=1)
    if not active.any():
        return None
    t = shared["t"].to_numpy()
    return float(t[active][0]), float(t[active][-1])


def _shade(ax, window):
    if window:
        ax.axvspan(*window, color="0.88", zorder=0, linewidth=0)


def errors(results, trial=None, controllers=None, labels=None, axes=AXES, width=TWO_COLUMN,
           height=None, title=None):
    """Tracking errors e = q - q_d of one kept trial, one panel per axis (in two columns),
    every controller on each; the force pulse shaded. Returns the Matplotlib figure."""
    trial = kept_trial(results, trial)
    controllers = list(controllers or results.controllers)
    signals = results.timeseries(trial, controllers)
    window = pulse_window(signals)
    chosen = [AXES.index(a) for a in axes]
    rows = (len(chosen) + 1) // 2
    columns = 1 if len(chosen) == 1 else 2
    panel_height = min(0.6 * width / columns, 2.4)
    fig, grid = plt.subplots(rows, columns, sharex=True, squeeze=False,
                             figsize=(width, height or rows * panel_height + 0.8))
    panels = grid.T.flat if rows * columns == len(chosen) else grid.flat
    panels = list(panels)[:len(chosen)]
    for ax in list(grid.flat)[len(chosen):]:
        ax.set_visible(False)
    look = looks(controllers)
    for controller in controllers:
        t, e = signal(signals, controller, "e")
        style = look[controller]
        for ax, k in zip(panels, chosen):
            ax.plot(t, e[:, k], color=style["color"], linestyle=style["linestyle"],
                    label=label_of(controller, labels))
    for ax, k in zip(panels, chosen):
        ax.set_ylabel(f"e$_{{{AXIS_SYMBOLS[k]}}}$ ({AXIS_UNITS[k]})")
        ax.grid(True, alpha=0.3)
        _shade(ax, window)
    for ax in grid[-1]:
        ax.set_xlabel("t (s)")
    bottom = legend_below(fig, *panels[0].get_legend_handles_labels())
    top = title_above(fig, title)
    fig.tight_layout(rect=(0, bottom, 1, top), h_pad=0.4, w_pad=0.8)
    return fig


def forces(results, trial=None, controllers=None, labels=None, width=TWO_COLUMN, zoom=True,
           title=None):
    """Actuator forces of one kept trial: one row per controller, its six legs on its own
    scale (kN), the moving average bold over the raw trace; beside it a zoom around the force
    pulse when the trial has one (and `zoom`). Returns the Matplotlib figure."""
    trial = kept_trial(results, trial)
    controllers = list(controllers or results.controllers)
    signals = results.timeseries(trial, controllers)
    window = pulse_window(signals) if zoom else None
    columns = 2 if window else 1
    row_height = 0.32 * width if columns == 2 else 0.22 * width
    fig, grid = plt.subplots(len(controllers), columns,
                             figsize=(width, row_height * len(controllers) + 0.7),
                             squeeze=False, sharex="col")
    for r, controller in enumerate(controllers):
        t, force = signal(signals, controller, "force")
        period = float(np.median(np.diff(t))) if t.size > 1 else 1.0
        smooth = uniform_filter1d(force, max(1, int(round(FORCE_SMOOTHING / period))), axis=0,
                                  mode="nearest")
        panels = [(grid[r, 0], slice(None))]
        if window:
            near = (t >= window[0] - PULSE_MARGIN) & (t <= window[1] + PULSE_MARGIN)
            panels.append((grid[r, 1], near))
        for ax, keep in panels:
            for leg in range(force.shape[1]):
                ax.plot(t[keep], force[keep, leg] / 1e3, color=LEG_COLOURS[leg], alpha=0.25,
                        linewidth=0.4)
                ax.plot(t[keep], smooth[keep, leg] / 1e3, color=LEG_COLOURS[leg],
                        label=f"leg {leg + 1}" if r == 0 and ax is grid[0, 0] else None)
            ax.set_ylabel("f (kN)")
            ax.grid(True, alpha=0.3)
            _shade(ax, window)
        title_points = FontProperties(size=rcParams["axes.titlesize"]).get_size_in_points()
        panel_chars = int(0.8 * width / columns * 72 / (0.6 * title_points))
        grid[r, 0].set_title(textwrap.fill(label_of(controller, labels), panel_chars),
                             loc="left")
        if window and r == 0:
            grid[r, 1].set_title("around the pulse", loc="left")
    for ax in grid[-1]:
        ax.set_xlabel("t (s)")
    bottom = legend_below(fig, *grid[0, 0].get_legend_handles_labels())
    top = title_above(fig, title)
    fig.tight_layout(rect=(0, bottom, 1, top), h_pad=0.4)
    return fig
