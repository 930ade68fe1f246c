"""How stewartlab's figures look: readable names for controllers, one distinct style per
controller (a colour-blind-safe palette crossed with line styles, and markers, so that 32
controllers stay apart), the paper style (journal column widths, TrueType fonts embedded) and
saving in several formats."""
import contextlib
import os
import re

import matplotlib as mpl
import matplotlib.pyplot as plt

ONE_COLUMN = 3.5    # in: a journal's single column
TWO_COLUMN = 7.16   # in: its full width
# Okabe and Ito's palette, distinct under the common colour-vision deficiencies (black dropped:
# it is the reference lines' colour).
PALETTE = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442",
           "#999999"]
LINESTYLES = ["-", "--", "-.", ":"]
MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*"]
# The paper's laws keep one look everywhere: TSMC solid blue, RN dashed vermilion, CTSMC
# dash-dotted green, their sweep variants in the same colour with other line styles.
PAPER_LAWS = {"tsmc_prototype": "TSMC prototype", "robust_nonlinear": "Robust nonlinear",
              "ctsmc": "CTSMC"}
OTHER_NAMES = {"leg_pid": "leg PID", "computed_torque": "computed torque"}
VARIANT = re.compile(r"^(?P<base>[^\[]+)\[(?P<values>.*)\]$")
AXES = ["X", "Y", "Z", "alpha", "beta", "gamma"]
AXIS_SYMBOLS = ["X", "Y", "Z", "α", "β", "γ"]
AXIS_UNITS = ["m", "m", "m", "rad", "rad", "rad"]


def base_of(controller):
    """The law a sweep variant varies (`tsmc_prototype[k1=5000]` -> `tsmc_prototype`)."""
    match = VARIANT.match(controller)
    return match["base"] if match else controller


def label_of(controller, labels=None):
    """The name a reader sees: `labels[controller]` when given, else the law's readable name,
    a sweep variant with its values (`TSMC prototype, k1 = 5000`)."""
    if labels and controller in labels:
        return labels[controller]
    match = VARIANT.match(controller)
    base = match["base"] if match else controller
    name = PAPER_LAWS.get(base, OTHER_NAMES.get(base, base))
    if not match:
        return name
    values = ", ".join(part.replace("=", " = ") for part in match["values"].split(","))
    return f"{name}, {values}"


def looks(controllers):
    """controller -> dict(color, linestyle, marker), distinct for up to 32 controllers: the
    paper's laws (and their sweep variants) in their own colours, every other controller on the
    next unused (colour, line style) of the rest of the palette; markers cycle beside them."""
    fixed = {base: PALETTE[k] for k, base in enumerate(PAPER_LAWS)}
    others = [(c, line) for line in LINESTYLES for c in PALETTE[len(fixed):]]
    spare = [(c, line) for line in LINESTYLES for c in PALETTE[:len(fixed)]]
    used, out = set(), {}

    def take(candidates):
        return next((look for look in candidates if look not in used), None)

    for k, controller in enumerate(controllers):
        base = base_of(controller)
        look = take((fixed[base], line) for line in LINESTYLES) if base in fixed else None
        look = (look or take(others) or take(spare)
                or (PALETTE[k % len(PALETTE)], LINESTYLES[k % len(LINESTYLES)]))
        used.add(look)
        out[controller] = {"color": look[0], "linestyle": look[1],
                           "marker": MARKERS[k % len(MARKERS)]}
    return out


PAPER_RC = {
    "font.size": 8, "axes.titlesize": 8, "axes.labelsize": 8, "legend.fontsize": 7,
    "xtick.labelsize": 7, "ytick.labelsize": 7, "lines.linewidth": 1.0,
    "axes.linewidth": 0.6, "grid.linewidth": 0.4, "legend.frameon": False,
    "pdf.fonttype": 42, "ps.fonttype": 42, "svg.fonttype": "none",  # real text, embedded
    "savefig.dpi": 300, "figure.dpi": 100,
}
# The report's figures are the paper's, saved at a screen's resolution.
REPORT_RC = {**PAPER_RC, "savefig.dpi": 150}


@contextlib.contextmanager
def paper_style():
    """Matplotlib settings for a journal figure (8 pt text, TrueType fonts embedded)."""
    with mpl.rc_context(PAPER_RC):
        yield


def report_style():
    return mpl.rc_context(REPORT_RC)


FORMATS = ("pdf", "svg", "png")


def save(fig, stem, formats=FORMATS):
    """Writes `stem.<format>` for each format (pdf, svg, png); returns the paths, and closes
    the figure."""
    unknown = [f for f in formats if f not in FORMATS]
    if unknown:
        raise ValueError(f"figure formats {unknown}: allowed are {', '.join(FORMATS)}")
    paths = []
    for form in formats:
        path = f"{os.fspath(stem)}.{form}"
        fig.savefig(path, format=form)
        paths.append(path)
    plt.close(fig)
    return paths
