"""The report's sweep section: the table of every controller's medians, and the figures of
stewartlab.figures.sweeps: each metric against each swept value (one figure per base
controller), the Pareto fronts, and each base controller's variants as paired ratios to the
reference law."""
import stewartlab.figures as sf
from stewartlab.figures.sweeps import SWEEP_METRICS, fmt, run_table, short_name, summaries
from stewartlab.figures.sweeps import variants as sweep_variants
from signal_figures import save


def file_stem(prefix, base):
    return f"{prefix}-{''.join(ch if ch.isalnum() or ch in '-_' else '_' for ch in base)}"


def sweep_section(results, runs, out_dir, html_table, label, reference, formats):
    """The HTML and figures of a sweep file's section, as (html, [(file, title)])."""
    controllers = list(runs)
    variants, bases = sweep_variants(results, controllers)
    stats = summaries(run_table(results, controllers))
    figures = []
    for base in dict.fromkeys(bases.values()):
        figures.append((save(sf.sweep(results, base, controllers), out_dir,
                             file_stem("sweep", base), formats),
                        f"Sweep of {label(base)}: each metric against each swept value "
                        "(medians of ok runs, bars the IQR; failure rate with Wilson 95 %)"))
    figures.append((save(sf.pareto(results, controllers), out_dir, "pareto", formats),
                    "Pareto fronts: ITSE against peak force and chattering (medians of ok "
                    "runs)"))
    for base in dict.fromkeys(bases.values()):
        if base != reference and reference in runs:
            figures.append((save(sf.ratios(results, base, reference), out_dir,
                                 file_stem("ratios", base), formats),
                            f"{label(base)}'s variants against {label(reference)}: paired "
                            "median ratios of accuracy (bands: bootstrap 95 %; below 1: more "
                            "accurate)"))
    header = (["controller", "base", "swept values"] + [t for _, t, _ in SWEEP_METRICS]
              + ["failure rate [Wilson 95 %]"])
    rows = []
    for c in runs:
        s = stats[c]
        rows.append([c, label(bases.get(c, "–")), short_name(c, variants) if c in variants
                     else "–"] + [fmt(s[m][0]) for m, _, _ in SWEEP_METRICS]
                    + [f"{fmt(s['failure'][0])} [{fmt(s['failure'][1])}, "
                       f"{fmt(s['failure'][2])}]"])
    return ("<h2>Sweep: medians of ok runs per controller</h2>" + html_table(header, rows),
            figures)
