"""The report's figures of one trial's signals, in the paper's form (stewartlab.figures.errors
and forces): Fig. 2 (errors) and Fig. 3 (forces). Laws outside the paper (baselines, a
researcher's own) get figures of their own, so that a baseline's 770 kN does not flatten the
paper's laws."""
import os

import stewartlab.figures as sf
from stewartlab.figures.style import PAPER_LAWS, base_of


def split_paper_and_others(controllers):
    """(the paper's laws and their sweep variants, in the file's order; every other)."""
    paper = [c for c in controllers if base_of(c) in PAPER_LAWS]
    return paper, [c for c in controllers if base_of(c) not in PAPER_LAWS]


def signal_figures(results, trial, controllers, out_dir, formats):
    """Writes the signal figures of a kept trial; returns [(file name, caption)]."""
    paper, others = split_paper_and_others(controllers)
    figures = []
    groups = [(paper, "", "the paper's laws"), (others, "-baselines", "the other laws")]
    if not paper:
        groups = [(others, "", "every law")]
    for group, suffix, who in groups:
        if not group:
            continue
        form = " (the paper's Fig. 2)" if group is paper else ""
        fig = sf.errors(results, trial, group, title=f"Tracking errors e = q - q_d, {who}, "
                                                     f"trial {trial} (grey: force pulse)")
        figures.append((save(fig, out_dir, f"errors{suffix}", formats),
                        f"Tracking errors per axis, {who}{form}"))
        form = " (the paper's Fig. 3)" if group is paper else ""
        fig = sf.forces(results, trial, group, title=f"Actuator forces, {who}, trial {trial}: "
                                                     "moving average bold, raw trace faint")
        figures.append((save(fig, out_dir, f"forces{suffix}", formats),
                        f"Actuator forces per law, {who}{form}"))
    return figures


def save(fig, out_dir, stem, formats):
    """Writes the figure in every format asked for; returns the file the page shows (the PNG,
    else the SVG, else the PDF)."""
    paths = sf.save(fig, os.path.join(out_dir, stem), formats)
    for form in ("png", "svg", "pdf"):
        if form in formats:
            return os.path.basename(paths[formats.index(form)])
    return os.path.basename(paths[0])
