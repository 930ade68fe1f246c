"""stewartlab-report: a results file (HDF5) turned into a report a researcher reads at a glance.

    stewartlab-report results/paper.h5 --out report/paper

Writes DIR/index.html with its figures beside it (PNG; --format png,pdf,svg for more; drawn by
stewartlab.figures):
  errors.png      the paper's three laws' position/orientation errors, one panel per axis (the
                  paper's Fig. 2) for one trial;
  forces.png      their actuator forces, one row per law with a zoom around the pulse (Fig. 3);
  errors-baselines.png, forces-baselines.png   the same for the other laws;
  itse.png        ITSE per axis and controller (with the paper's Table 1 for the paper study);
  robustness.png  with several trials: ITSE spread per controller and against each sampled
                  parameter;
  sensitivity.png with several trials: tornado plot of each drawn parameter's PRCC with ITSE;
  itse-ecdf.png   with several trials: empirical CDFs of ITSE, one panel per axis;
  sweep-<base>.png, pareto.png   for a sweep: each metric against each swept value, and the
                  Pareto fronts of ITSE against peak force and against chattering;
  search-convergence.png, search-signals.png   for a search file (`stewartlab search`: a
                  [search] table): the objective of each evaluation with the worst so far, and
                  the worst evaluation's signals beside a reference's, re-run by the report
                  through the bindings when the file did not keep them (search_section.py);
  study.toml      the file's resolved study, which the worst cases' replay commands run;
  animation-trial<ID>.mp4 (or .gif)   with --animate ID: the platform moving;
  viewer-trial<ID>.html   with --viewer: the platform of the signals' trial in 3-D in the
                  browser, one self-contained page (stewartlab.viewer).
The page opens with the summary `stewartlab info` prints of the file, cell for cell
(summary_table.py), and Theorem 1's bounds per controller. With several trials it also holds
ITSE's median, IQR, 5th/95th percentiles and failure rate (Wilson 95 %) per law and axis, paired comparisons against a reference law (--reference:
win rate, median ratio with a seeded bootstrap interval, Wilcoxon p) and the sensitivity table;
always the five worst trials per controller with their draws and the command replaying each.
The file is read through stewartlab.results (python/stewartlab), the package's one reader.
Exit codes: 0 written; 2 invalid input (not a stewartlab results file of format version 2, a
damaged or cut file, an unknown trial or --reference, an --out that cannot be a folder); 1 a failure while
reading or writing (a checksum failure, a folder that turned unwritable).
"""
import argparse
import csv
import html
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import numpy as np  # noqa: E402

# The stewartlab package from the same checkout (python/ beside apps/), so that the report runs
# from the source tree without an install.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import stewartlab.results as sr  # noqa: E402
import stewartlab.search as ss  # noqa: E402
import stewartlab.viewer as viewer  # noqa: E402
from stewartlab.results import InputError  # noqa: E402
import stewartlab.figures as sf  # noqa: E402
from stewartlab.figures.style import FORMATS, PAPER_LAWS  # noqa: E402
from stewartlab.figures.sweeps import run_table  # noqa: E402
from signal_figures import save, signal_figures  # noqa: E402
from statistics_section import AXES, ITSE_UNITS, fmt, statistics_section  # noqa: E402
from summary_table import (HEADER as SUMMARY_HEADER, REQUIREMENT_HEADER,  # noqa: E402
                           requirement_rows, summary_rows)
from worst_cases import worst_cases_section, write_replay_study  # noqa: E402
from search_section import search_section  # noqa: E402
from sweep_figures import sweep_section  # noqa: E402
from animation import animate_trial  # noqa: E402


def requirement_section(results, controllers):
    """The requirements' table, as `stewartlab info` prints it (none without [requirements])."""
    if not results.requirements:
        return []
    return ["<h3>Requirements</h3>",
            "<p>Runs that met each requirement (margin >= 0; a run cut short meets none), the "
            "pass rate with its exact (Clopper-Pearson) 95 % interval, and the worst margin "
            "(distance from violation in the requirement's units, negative: violated) with its "
            "trial.</p>",
            html_table(REQUIREMENT_HEADER, requirement_rows(results, controllers, label))]


DEFAULT_PAPER_TABLE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                   "data", "paper-table1.csv")


def read_paper_table(path):
    """data/paper-table1.csv: axis -> {law: ITSE}."""
    table = {}
    with open(path, newline="") as stream:
        rows = [row for row in csv.reader(stream) if row and not row[0].startswith("#")]
    header = rows[0]
    for row in rows[1:]:
        table[row[0]] = {law: float(value) for law, value in zip(header[1:], row[1:])}
    return table


def controllers_of(results, chosen=None):
    """The controllers in the study file's order, or those `chosen` (checked) in that order."""
    present = results.controllers
    if not chosen:
        return present
    unknown = [c for c in chosen if c not in present]
    if unknown:
        raise InputError(f"--controllers: no controller {', '.join(unknown)} in the file "
                         f"(it has: {', '.join(present)})")
    return list(chosen)


def split_controllers(text):
    """--controllers a,b: split at the commas outside brackets, since a sweep variant's name
    holds its own (tsmc_prototype[k1=1000,epsilon=0.001])."""
    return [c for c in re.split(r",(?![^\[]*\])", text) if c]


def theory_rows(runs):
    """Theorem 1's measured and predicted bounds per controller (medians of ok runs; NaN for a
    law without them)."""
    def med(values):
        return float(np.median(values)) if values.size else np.nan

    rows = []
    for controller, r in runs.items():
        ok = r["status"] == "ok"
        rows.append([label(controller)] + [fmt(med(r[name][ok])) for name in
                                           ("s_bound_final", "theory_delta", "theory_t1")])
    return rows


def html_table(header, rows):
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in row) + "</tr>"
                   for row in rows)
    return f"<table><tr>{head}</tr>{body}</table>"


def prepare_out_dir(out_dir):
    """The report folder, created if missing; bad paths are input errors with the reason."""
    if os.path.exists(out_dir) and not os.path.isdir(out_dir):
        raise InputError(f"--out {out_dir}: is a file, not a folder")
    try:
        os.makedirs(out_dir, exist_ok=True)
    except OSError as err:
        raise InputError(f"--out {out_dir}: cannot create the folder: {err.strerror}") from err
    if not os.access(out_dir, os.W_OK | os.X_OK):
        raise InputError(f"--out {out_dir}: cannot write in the folder (read-only)")


def label(controller):
    """Names in the page's tables: the paper's laws by name, every other as the file names it
    (so that a reader can pass it to --controllers); the figures use readable names."""
    return PAPER_LAWS.get(controller, controller)


def write_report(path, out_dir, trial, paper_table_path, chosen=None, reference=None,
                 animate=None, with_viewer=False, formats=("png",)):
    with sf.report_style():
        return _write_report(path, out_dir, trial, paper_table_path, chosen, reference,
                             animate, with_viewer, formats)


def _write_report(path, out_dir, trial, paper_table_path, chosen, reference, animate,
                  with_viewer, formats):
    results = sr.open(path)
    prepare_out_dir(out_dir)
    ids = [int(i) for i in results.trial_ids]
    if not ids:
        raise InputError(f"{path}: holds no finished trial yet")
    kept_ids = results.timeseries_trials
    if trial is None:
        trial = kept_ids[0] if kept_ids else None
    elif trial not in kept_ids:
        raise InputError(f"{path}: no signals of trial {trial} (trials with signals: "
                         f"{kept_ids})")
    if animate is not None and animate not in kept_ids:
        raise InputError(f"--animate {animate}: no signals of trial {animate} in {path} "
                         f"(trials with signals: {kept_ids})")
    controllers = controllers_of(results, chosen)
    runs = run_table(results, controllers)
    if reference is None:
        reference = controllers[0]
    elif reference not in runs:
        raise InputError(f"--reference {reference}: not a controller of {path} (its "
                         f"controllers: {', '.join(runs)})")
    # Beside the paper's Table 1 like the paper: one simulation with its three laws.
    has_laws = all(law in runs for law in PAPER_LAWS)
    paper = read_paper_table(paper_table_path) if (
        has_laws and len(ids) == 1 and paper_table_path
        and os.path.exists(paper_table_path)) else None
    figures = []
    if trial is not None:
        figures += signal_figures(results, trial, controllers, out_dir, formats)
    figures.append((save(sf.itse_bars(results, controllers, paper_table=paper), out_dir, "itse",
                         formats),
                    "ITSE per axis: median over ok trials" + ("; black: the paper's Table 1"
                                                                if paper else "")))
    params = {name: results.trials[name].to_numpy() for name in results.trials.columns
              if name not in ("trial_id", "seed")}
    if len(ids) > 1:
        figures.append((save(sf.robustness(results, controllers), out_dir, "robustness",
                             formats),
                        "Robustness over the trials: ITSE X+Y+Z per controller and against "
                        "each drawn parameter (red x: failed runs)"))

    study_path = write_replay_study(results, out_dir)
    search = ss.read(results)
    # A search file's section (its figures inside it) follows the summary it qualifies.
    search_html = [] if search is None else [search_section(
        results, search, study_path, out_dir, html_table, label, formats)]
    final_window = results.config["study"]["run"]["final_window"]
    sections = [f"<h2>Summary over {len(ids)} trial(s)</h2>",
                "<p>As <code>stewartlab info</code> prints it: medians over the ok runs ('-': "
                f"none); final |e|max over the last {final_window:g} s and the axes, peak force over "
                "the legs, wall time of every run; the failure rate with its exact "
                "(Clopper-Pearson) 95 % interval.</p>",
                html_table(SUMMARY_HEADER, summary_rows(results, controllers, label)),
                *requirement_section(results, controllers),
                *search_html,
                "<h2>Theorem 1's bounds (medians of ok runs)</h2>",
                html_table(["controller", "measured max ||s||, final", "Δ (Thm. 1)",
                            "t1 (s, Thm. 1)"], theory_rows(runs))]
    if paper and trial is not None:
        rows = []
        for k, axis in enumerate(AXES):
            here = {law: runs[law]["itse"][ids.index(trial), k] for law in PAPER_LAWS
                    if law in runs}
            row = [axis] + [fmt(here.get(law)) for law in PAPER_LAWS]
            row += [f"{paper[axis][law]:.4f}" for law in PAPER_LAWS]
            if "tsmc_prototype" in here and "robust_nonlinear" in here:
                row.append(f"{here['robust_nonlinear'] / here['tsmc_prototype']:.1f} "
                           f"({paper[axis]['robust_nonlinear'] / paper[axis]['tsmc_prototype']:.1f})")
            rows.append(row)
        sections += [f"<h2>ITSE of trial {trial} beside the paper's Table 1</h2>",
                     html_table(["axis"] + [f"{n} (here)" for n in PAPER_LAWS.values()]
                                + [f"{n} (paper)" for n in PAPER_LAWS.values()]
                                + ["RN/TSMC here (paper)"], rows)]
    if len(ids) > 1:
        text, more = statistics_section(results, runs, params, results.trial_units, reference,
                                        label, html_table, out_dir, formats)
        sections.append(text)
        figures += more
    sections.append(worst_cases_section(results, runs, study_path, html_table, label, search))
    if not results.sweeps.empty:
        text, more = sweep_section(results, runs, out_dir, html_table, label, reference,
                                   formats)
        sections.append(text)
        figures += more
    media = ""
    if with_viewer and trial is not None:
        name = f"viewer-trial{trial}.html"
        viewer.write_viewer(results, trial, os.path.join(out_dir, name), controllers)
        sections.insert(0, f"<p><a href='{name}'>Trial {trial} in 3-D</a>: the platform, its "
                           "legs coloured by force, a time slider and the error plot "
                           "(opens in the browser, no network needed).</p>")
    if animate is not None:
        name = animate_trial(results, animate, controllers[0], out_dir)
        tag = (f"<video src='{name}' controls loop></video>" if name.endswith(".mp4")
               else f"<img src='{name}' alt='animation'>")
        media = (f"<h2>Trial {animate}, {html.escape(label(controllers[0]))}: the platform "
                 f"moving (grey ghost: the reference pose)</h2>{tag}")
    done = results.completeness
    banner = "" if done.complete else (
        f"<p class='warn'>Incomplete: {done.trials_in} of {done.trials_planned} trials are in "
        "the file (the study was stopped or is still running).</p>")
    images = "".join(f"<h2>{html.escape(t)}</h2><img src='{name}' alt='{html.escape(t)}'>"
                     for name, t in figures)
    a = results.attrs
    study = results.study
    page = f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>stewartlab report: {html.escape(study)}</title>
<style>body{{font-family:sans-serif;max-width:1200px;margin:2em auto}}
table{{border-collapse:collapse;font-size:0.85em}}td,th{{border:1px solid #ccc;padding:3px 6px}}
img,video{{max-width:100%}}.warn{{background:#fdd;padding:0.5em}}</style></head><body>
<h1>stewartlab report: study “{html.escape(study)}”</h1>
<p>From {html.escape(os.path.abspath(path))}: stewartlab {html.escape(str(a.get('stewartlab_version', '')))},
revision {html.escape(str(a.get('git_revision', '')))}, created {html.escape(str(a.get('created_utc', '')))},
seed {results.seed}.</p>
{banner}{''.join(sections)}{images}{media}
</body></html>
"""
    with open(os.path.join(out_dir, "index.html"), "w", encoding="utf-8") as stream:
        stream.write(page)
    return os.path.join(out_dir, "index.html")


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    parser = argparse.ArgumentParser(
        prog="stewartlab-report",
        description="The report (HTML + PNG) of a stewartlab results file.")
    parser.add_argument("results", help="results file (HDF5) written by stewartlab")
    parser.add_argument("--out", required=True, help="report folder (created if missing)")
    parser.add_argument("--trial", type=int, default=None,
                        help="trial whose signals are plotted (default: the first kept)")
    parser.add_argument("--controllers", default=None,
                        help="comma-separated controllers to show, in this order (default: all, "
                             "in the study file's order)")
    parser.add_argument("--paper-table", default=DEFAULT_PAPER_TABLE,
                        help="the paper's Table 1 (CSV), shown for a one-trial study with the "
                             "paper's three laws")
    parser.add_argument("--reference", default=None, metavar="NAME",
                        help="controller every other is compared with, trial by trial "
                             "(default: the first controller in the file)")
    parser.add_argument("--animate", type=int, default=None, metavar="TRIAL",
                        help="also write an animation of this kept trial's platform under the "
                             "first controller shown (MP4 with ffmpeg, else GIF)")
    parser.add_argument("--viewer", action="store_true",
                        help="also write viewer-trial<ID>.html: the signals' trial in 3-D in "
                             "the browser (three.js), with its controllers to choose from")
    parser.add_argument("--format", default="png", metavar="LIST",
                        help="figure formats, comma-separated from png, pdf, svg (default png; "
                             "the page shows the PNG, else the SVG)")
    args = parser.parse_args(argv)
    formats = tuple(f.strip() for f in args.format.split(",") if f.strip())
    unknown = [f for f in formats if f not in FORMATS]
    if unknown or not formats:
        print(f"stewartlab-report: error: --format {args.format}: allowed are "
              f"{', '.join(FORMATS)} (comma-separated)", file=sys.stderr)
        return 2
    written = []

    def report():
        chosen = split_controllers(args.controllers) if args.controllers else None
        written.append(write_report(args.results, args.out, args.trial, args.paper_table, chosen,
                                    args.reference, args.animate, args.viewer, formats))

    # The report also takes a RuntimeError for a damaged or incomplete file.
    code = sr.run_on_file("stewartlab-report", args.results, report, damaged=(RuntimeError,))
    if code == 0:
        print(f"wrote {written[0]}")
    return code


if __name__ == "__main__":
    sys.exit(main())
