"""Layout that a reader can trust: figure-wide legends below the panels that never run off the
figure (as many columns as the longest label lets fit in the figure's width, as many rows as
that takes, the figure made taller by their height, reserved before tight_layout places the
panels), and
`problems`, which finds any text or legend outside the figure or over another."""
import math

from matplotlib import rcParams
from matplotlib.font_manager import FontProperties


def legend_below(fig, handles, names, fontsize=None):
    """Draws the legend under the panels; returns the fraction of the figure's height it uses
    (the bottom of tight_layout's rect). fontsize: points, default the legend's rc size."""
    if not names:
        return 0.0
    if fontsize is None:
        fontsize = FontProperties(size=rcParams["legend.fontsize"]).get_size_in_points()
    char_width = 0.6 * fontsize / 72  # inches, about, for matplotlib's default sans font
    entry_width = (max(len(n) for n in names) + 5) * char_width  # text plus the line sample
    columns = max(1, min(len(names), int(fig.get_figwidth() * 0.95 // entry_width)))
    rows = math.ceil(len(names) / columns)
    # The figure grows by the legend's height, so that many entries never squeeze the panels.
    legend_height = rows * 1.45 * fontsize / 72 + 0.12
    fig.set_figheight(fig.get_figheight() + legend_height)
    fig.legend(handles, names, loc="lower center", ncol=columns, frameon=False,
               fontsize=fontsize)
    return legend_height / fig.get_figheight()


def title_above(fig, title):
    """Draws a figure title above the panels; returns the top of tight_layout's rect, which
    leaves the title its own band (tight_layout alone may let top tick labels reach it)."""
    if not title:
        return 1.0
    fontsize = FontProperties(size=rcParams["figure.titlesize"]).get_size_in_points()
    band = 1.8 * fontsize / 72  # inches
    fig.suptitle(title, y=1 - 0.25 * band / fig.get_figheight(), va="top")
    return 1 - band / fig.get_figheight()


def _within(value, limits):
    """Whether a tick at `value` is drawn: inside the view limits (the ticker also lists
    locations just outside them, which are not drawn)."""
    low, high = sorted(limits)
    margin = 1e-9 * max(abs(low), abs(high), 1e-300)
    return low - margin <= value <= high + margin


def _boxes(fig):
    """(name, window extent) of every visible text a reader must see: titles, axis labels,
    tick labels, legends and their texts."""
    renderer = fig.canvas.get_renderer()
    out = []
    texts = [("suptitle", fig._suptitle)] if fig._suptitle else []
    for legend in fig.legends:
        out.append(("figure legend", legend.get_window_extent(renderer)))
    for k, ax in enumerate(fig.axes):
        if not ax.get_visible():
            continue
        texts += [(f"axes {k} title", ax.title), (f"axes {k} left title", ax._left_title),
                  (f"axes {k} x label", ax.xaxis.label), (f"axes {k} y label", ax.yaxis.label)]
        for axis, name, limits in ((ax.xaxis, "x", ax.get_xlim()),
                                   (ax.yaxis, "y", ax.get_ylim())):
            texts += [(f"axes {k} {name} tick {t.get_text()}", t)
                      for t in axis.get_ticklabels(which="both")
                      if _within(t.get_position()[0 if name == "x" else 1], limits)]
        if ax.get_legend() is not None:
            out.append((f"axes {k} legend", ax.get_legend().get_window_extent(renderer)))
    for name, text in texts:
        if text.get_visible() and text.get_text().strip():
            out.append((name, text.get_window_extent(renderer)))
    return out


def problems(fig):
    """What a reader would find clipped or overlapping: texts and legends outside the figure,
    and pairs of them that overlap (tick labels of one axis among themselves included).
    Returns a list of messages, empty for a clean figure."""
    fig.canvas.draw()
    width, height = fig.canvas.get_width_height()
    boxes = _boxes(fig)
    found = []
    for name, box in boxes:
        if box.x0 < -1 or box.y0 < -1 or box.x1 > width + 1 or box.y1 > height + 1:
            found.append(f"{name} lies outside the figure ({box.x0:.0f}..{box.x1:.0f} x "
                         f"{box.y0:.0f}..{box.y1:.0f} of {width} x {height} px)")
    for i, (a, box_a) in enumerate(boxes):
        for b, box_b in boxes[i + 1:]:
            overlap_x = min(box_a.x1, box_b.x1) - max(box_a.x0, box_b.x0)
            overlap_y = min(box_a.y1, box_b.y1) - max(box_a.y0, box_b.y0)
            if overlap_x > 1 and overlap_y > 1:
                found.append(f"{a} overlaps {b}")
    return found
