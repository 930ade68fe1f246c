"""The report's figures of one trial's signals, in the paper's form.

Fig. 2 (errors): one panel per axis, the paper's three laws with distinct line styles so that
none hides another. Fig. 3 (forces): one row per law with its six leg forces on the law's own
scale, and beside it a zoom around the force pulse. Laws outside the paper (baselines, a
researcher's own) get figures of their own, so that a baseline's 770 kN does not flatten the
paper's laws. Legends sit outside the data.
"""
import os

import matplotlib.pyplot as plt
import numpy as np

from figure_layout import legend_below
from statistics_section import AXES

AXIS_UNITS = ["m", "m", "m", "rad", "rad", "rad"]
PAPER_LAWS = {"tsmc_prototype": "TSMC prototype", "robust_nonlinear": "Robust nonlinear",
              "ctsmc": "CTSMC"}
# The paper's laws keep one look everywhere: TSMC solid, RN dashed, CTSMC dash-dotted.
PAPER_STYLES = {"tsmc_prototype": ("tab:blue", "-"), "robust_nonlinear": ("tab:orange", "--"),
                "ctsmc": ("tab:green", "-.")}
OTHER_STYLES = [("tab:red", "-"), ("tab:purple", "--"), ("tab:brown", "-."), ("tab:pink", ":"),
                ("tab:gray", "-"), ("tab:olive", "--"), ("tab:cyan", "-.")]
LEG_COLOURS = plt.cm.tab10(np.arange(6))
PULSE_MARGIN = 0.3  # s shown on each side of the pulse in the zoom panels


def label(controller):
    return PAPER_LAWS.get(controller, controller)


def split_paper_and_others(controllers):
    """(the paper's laws present, in the file's order; every other controller)."""
    paper = [c for c in controllers if c in PAPER_LAWS]
    return paper, [c for c in controllers if c not in PAPER_LAWS]


def styles(controllers):
    others = iter(OTHER_STYLES * (1 + len(controllers) // len(OTHER_STYLES)))
    return {c: PAPER_STYLES[c] if c in PAPER_STYLES else next(others) for c in controllers}


def signal(signals, controller, name):
    """(t, values (samples, 6)) of one controller's signal in a trial's frame (from
    stewartlab.results' timeseries), up to the run's end."""
    run = signals[signals["controller"] == controller]
    columns = [c for c in run.columns if c.startswith(name + "_")]
    return run["t"].to_numpy(), run[columns].to_numpy()


def shade(ax, window):
    if window:
        ax.axvspan(*window, color="0.85", zorder=0)


def plot_errors(signals, trial, controllers, title, out_path, window):
    """Tracking errors, one panel per axis, every controller on each."""
    fig, axes = plt.subplots(3, 2, figsize=(11, 8.5), sharex=True)
    look = styles(controllers)
    for controller in controllers:
        t, e = signal(signals, controller, "e")
        colour, line = look[controller]
        for k, ax in enumerate(axes.T.flat):
            ax.plot(t, e[:, k], color=colour, linestyle=line, linewidth=1.1,
                    label=label(controller) if k == 0 else None)
    for k, ax in enumerate(axes.T.flat):
        ax.set_title(AXES[k])
        ax.set_ylabel(f"e_{AXES[k]} ({AXIS_UNITS[k]})")
        ax.grid(True, alpha=0.3)
        shade(ax, window)
    for ax in axes[-1]:
        ax.set_xlabel("t (s)")
    note = " (grey: force pulse)" if window else ""
    fig.suptitle(f"{title}, trial {trial}{note}")
    bottom = legend_below(fig, *axes.flat[0].get_legend_handles_labels())
    fig.tight_layout(rect=(0, bottom, 1, 1))
    fig.savefig(out_path, dpi=110)
    plt.close(fig)


def plot_forces(signals, trial, controllers, title, out_path, window):
    """One row per controller: its six leg forces over the run (its own scale), and a zoom
    around the force pulse when the trial has one."""
    columns = 2 if window else 1
    fig, axes = plt.subplots(len(controllers), columns, figsize=(11, 2.6 * len(controllers) + 1),
                             squeeze=False, sharex="col")
    for r, controller in enumerate(controllers):
        t, force = signal(signals, controller, "force")
        panels = [(axes[r, 0], np.ones_like(t, dtype=bool))]
        if window:
            near = (t >= window[0] - PULSE_MARGIN) & (t <= window[1] + PULSE_MARGIN)
            panels.append((axes[r, 1], near))
        for ax, keep in panels:
            for leg in range(6):
                ax.plot(t[keep], force[keep, leg] / 1e3, color=LEG_COLOURS[leg], linewidth=0.8,
                        label=f"leg {leg + 1}" if (r == 0 and ax is axes[0, 0]) else None)
            ax.set_ylabel("f (kN)")
            ax.grid(True, alpha=0.3)
            shade(ax, window)
        axes[r, 0].set_title(f"{label(controller)}: actuator forces")
        if window:
            axes[r, 1].set_title(f"{label(controller)}: around the pulse")
    for ax in axes[-1]:
        ax.set_xlabel("t (s)")
    note = " (grey: force pulse)" if window else ""
    fig.suptitle(f"{title}, trial {trial}{note}")
    fig.legend(loc="lower center", ncol=6, frameon=False)
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    fig.savefig(out_path, dpi=110)
    plt.close(fig)


def signal_figures(signals, trial, controllers, out_dir, window):
    """Writes the signal figures of a kept trial (its stewartlab.results timeseries frame);
    returns [(file name, caption)]."""
    paper, others = split_paper_and_others(controllers)
    figures = []
    groups = [(paper, "", "the paper's laws"), (others, "-baselines", "the other laws")]
    if not paper:
        groups = [(others, "", "every law")]
    for group, suffix, who in groups:
        if not group:
            continue
        fig2 = f"errors{suffix}.png"
        fig3 = f"forces{suffix}.png"
        plot_errors(signals, trial, group, f"Tracking errors e = q - q_d, {who}",
                    os.path.join(out_dir, fig2), window)
        plot_forces(signals, trial, group, f"Actuator forces, {who}",
                    os.path.join(out_dir, fig3), window)
        form = " (the paper's Fig. 2)" if group is paper else ""
        figures.append((fig2, f"Tracking errors per axis, {who}{form}"))
        form = " (the paper's Fig. 3)" if group is paper else ""
        figures.append((fig3, f"Actuator forces per law, {who}{form}"))
    return figures
