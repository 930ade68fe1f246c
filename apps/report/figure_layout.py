"""Figure-wide legends below the panels that never run off the figure: as many columns as the
longest label lets fit in the figure's width, as many rows as that takes, and the height they
need reserved before tight_layout places the panels."""
import math


def legend_below(fig, handles, names, fontsize=9):
    """Draws the legend under the panels; returns the fraction of the figure's height it uses
    (the bottom of tight_layout's rect)."""
    if not names:
        return 0.0
    char_width = 0.6 * fontsize / 72  # inches, about, for matplotlib's default sans font
    entry_width = (max(len(n) for n in names) + 5) * char_width  # text plus the line sample
    columns = max(1, min(len(names), int(fig.get_figwidth() * 0.95 // entry_width)))
    rows = math.ceil(len(names) / columns)
    fig.legend(handles, names, loc="lower center", ncol=columns, frameon=False,
               fontsize=fontsize)
    return min(0.5, (rows * 1.5 * fontsize / 72 + 0.1) / fig.get_figheight())
