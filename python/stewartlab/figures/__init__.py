"""stewartlab's figures, the one place they are drawn (the report draws through them too).
Each function takes a stewartlab.results file and returns a Matplotlib figure; `save` writes it
as PDF, SVG and PNG. In `paper_style()` the figures are journal figures: 8 pt text with
TrueType fonts embedded, at one-column (ONE_COLUMN, 3.5 in) or two-column (TWO_COLUMN,
7.16 in) width, no run-bookkeeping titles.

    import stewartlab.results as sr, stewartlab.figures as sf
    r = sr.open("results/paper.h5")
    with sf.paper_style():
        sf.save(sf.errors(r, axes=["X", "Y", "Z"], width=sf.ONE_COLUMN), "fig2")

Controllers keep one look in every figure (`looks`): the paper's laws in their own colours,
sweep variants and a researcher's own laws on distinct colours and line styles; names come from
`labels` ({controller: name}) or readable defaults (`label_of`).
"""
from stewartlab.figures.layout import legend_below, problems
from stewartlab.figures.search import convergence as search_convergence
from stewartlab.figures.search import worst_beside_reference
from stewartlab.figures.signals import errors, forces
from stewartlab.figures.statistics import itse_bars, itse_ecdf, robustness, sensitivity
from stewartlab.figures.style import (ONE_COLUMN, TWO_COLUMN, label_of, looks, paper_style,
                                      report_style, save)
from stewartlab.figures.sweeps import pareto, ratios, sweep

__all__ = ["ONE_COLUMN", "TWO_COLUMN", "errors", "forces", "itse_bars", "itse_ecdf",
           "label_of", "legend_below", "looks", "paper_style", "pareto", "problems", "ratios",
           "report_style", "robustness", "save", "search_convergence", "sensitivity", "sweep",
           "worst_beside_reference"]
