"""The report's section of a worst-case search's file (stewartlab.search): how the search ran,
the worst evaluation with its point and the command that replays it, the requirements' margins
there and at a reference evaluation, the convergence figure (the objective of every evaluation
and the worst so far), and the worst evaluation's signals beside the reference's.

The reference is the evaluation at the box's centre when the file holds one with its signals,
else the kept evaluation nearest to the centre (in the unit cube of the box), and the page says
which. The search keeps the signals of its first `timeseries` evaluations only (the study's
key), so the worst's are often not in the file: the report then re-runs the worst itself
through the compiled bindings (worst_rerun: the replay command in process, into a temporary
file) and draws the re-run's signals, saying so, once it has checked that the re-run's
objective value and status are the file's; without the bindings, or when the check fails, the
page says why and gives the replay."""
import html

import numpy as np

import stewartlab.figures as sf
import worst_rerun
from signal_figures import save
from statistics_section import fmt
from worst_cases import REPLAY_STUDY, replay_command, replay_options

METHODS = {
    "corners": "the box's corners",
    "sobol": "points of the study's Sobol design",
    "optimizer": "the box's corners (or a Sobol start when they are more than half the budget), "
                 "then pagmo2's generational particle swarm, a generation per batch (Sobol "
                 "points alone when the budget is too small for one generation); the file "
                 "does not record where each generation starts",
}
CENTRE_TOLERANCE = 1e-9  # of the unit cube: an evaluation this close is at the centre


def reference_evaluation(search, kept, worst_row):
    """(row, how it was chosen) of the evaluation to show beside the worst: the kept one at the
    box's centre, else the kept one nearest to it (the first of equals); None when no other
    evaluation kept its signals."""
    distance = np.array([np.linalg.norm(search.unit_point(k) - 0.5)
                         for k in range(search.trial_ids.size)])
    rows = [k for k, t in enumerate(search.trial_ids) if int(t) in kept and k != worst_row]
    if not rows:
        return None
    row = min(rows, key=lambda k: distance[k])
    if distance[row] <= CENTRE_TOLERANCE:
        return row, "the evaluation at the box's centre"
    centre = np.flatnonzero(distance <= CENTRE_TOLERANCE)
    why = (f"the evaluation at the box's centre (trial {int(search.trial_ids[centre[0]])}) kept "
           "no signals" if centre.size else "no evaluation is at the box's centre")
    return row, (f"{why}: the kept evaluation nearest to it (distance {distance[row]:.3g} in "
                 "the unit cube of the box)")


def outcome_text(search, row, status):
    if not search.ok[row]:
        return f"the run was cut short ({status[row]})"
    return f"{search.objective} = {fmt(search.values[row])} {search.units}"


def point_rows(search, worst, reference):
    rows = []
    for j, d in enumerate(search.box):
        row = [f"{d.key} ({d.units})", fmt(d.low), fmt(d.high), fmt(search.points[worst, j])]
        if reference is not None:
            row.append(fmt(search.points[reference, j]))
        rows.append(row)
    return rows


def margin_rows(results, search, worst, reference):
    """Per requirement: its margin at the worst and the reference, the lowest over the
    evaluations with its trial, and the evaluations that met it. Margins as the requirements'
    table prints them (-inf: never met, or a run cut short)."""
    margins = np.asarray(results.metric(search.controller, "requirement_margin"), dtype=float)
    rows = []
    for k, (name, units) in enumerate(results.requirements.items()):
        m = margins[:, k]
        lowest = int(np.argmin(m))
        row = [name, units, f"{m[worst]:.3g}"]
        if reference is not None:
            row.append(f"{m[reference]:.3g}")
        rows.append(row + [f"{m[lowest]:.3g} (trial {int(search.trial_ids[lowest])})",
                           f"{int((m >= 0).sum())}/{m.size}"])
    return rows


def figure_html(name, caption):
    return f"<h3>{html.escape(caption)}</h3><img src='{name}' alt='{html.escape(caption)}'>"


def signals_figure(results, search, out_dir, label, formats, chosen, caption, rerun=None):
    """The worst's signals beside the reference's (chosen: reference_evaluation's), from the
    file or from the report's re-run of the worst (worst_rerun.Rerun); returns its HTML."""
    worst_trial = int(search.trial_ids[search.worst])
    reference_trial = int(search.trial_ids[chosen[0]])
    names = (f"worst: trial {worst_trial}" + (" (re-run by the report)" if rerun else ""),
             f"reference: trial {reference_trial}")
    fig = sf.worst_beside_reference(
        results, search, 0 if rerun else worst_trial, reference_trial, names,
        title=f"{label(search.controller)}: the worst evaluation beside the reference",
        worst_results=rerun.results if rerun else None)
    name = save(fig, out_dir, "search-signals", formats)
    return figure_html(name, f"The worst evaluation's signals (trial {worst_trial}{caption}) "
                             f"beside the reference's (trial {reference_trial}, {chosen[1]})")


def signals_part(results, search, study_path, out_dir, label, formats, chosen, status):
    """The HTML of the worst's signals beside the reference's: from the file when it kept
    them, else from the report's re-run of the worst (worst_rerun) when the bindings are
    there; else, or when the re-run is not the evaluation, a warning that says why."""
    worst_trial = int(search.trial_ids[search.worst])
    kept = results.timeseries_trials
    if worst_trial in kept:
        if not chosen:
            return [f"<p class='warn'>No evaluation but the worst (trial {worst_trial}) kept "
                    "its signals: there is none to show them beside.</p>"]
        return [signals_figure(results, search, out_dir, label, formats, chosen, "")]
    missing = (f"The worst evaluation's signals (trial {worst_trial}) are not in this file: the "
               f"search kept those of its first {len(kept)} evaluation(s) (trials {kept}; the "
               "study's <code>timeseries</code> key).")
    if chosen and worst_rerun.available():
        with worst_rerun.rerun_worst(study_path, search, str(status[search.worst])) as rerun:
            if not rerun.problem:
                return [f"<p>{missing} This report re-ran it in its own process, through the "
                        "compiled bindings, as the replay command above does (which writes "
                        f"them to replay-{worst_trial}.h5); the re-run is the evaluation: its "
                        f"{html.escape(outcome_text(search, search.worst, status))} (status "
                        f"{html.escape(rerun.status)}) is the file's.</p>",
                        signals_figure(results, search, out_dir, label, formats, chosen,
                                       ", re-run by the report", rerun)]
            why = (f"This report re-ran it to show them, but {html.escape(rerun.problem)}; "
                   "its signals are not shown.")
    elif chosen:
        why = ("The report re-runs it to show them when the compiled bindings "
               "(<code>stewartlab._core</code>) are importable, and they are not.")
    else:
        why = "No other evaluation kept its signals either: there is none to show them beside."
    return [f"<p class='warn'>{missing} {why} The replay command above writes them; a search "
            "run with <code>--set timeseries=-1</code> keeps every evaluation's.</p>"]


def search_section(results, search, study_path, out_dir, html_table, label, formats):
    """The HTML of a search file's section, its figures written into out_dir; the replay
    from study_path (worst_cases.write_replay_study's)."""
    controller = search.controller
    status = results.status(controller)
    worst = search.worst
    worst_trial = int(search.trial_ids[worst])
    kept = results.timeseries_trials
    chosen = reference_evaluation(search, kept, worst)
    reference = chosen[0] if chosen else None
    reference_trial = int(search.trial_ids[reference]) if chosen else None
    seeds = set(results.trials["seed"])
    parts = [f"<h2>Worst-case search: {html.escape(label(controller))}, objective "
             f"{html.escape(search.objective)} ({html.escape(search.units)})</h2>",
             f"<p>{search.trial_ids.size} evaluation(s) of a budget of {search.budget}, method "
             f"<code>{html.escape(search.method)}</code>: "
             f"{html.escape(METHODS.get(search.method, search.method))}. The search makes "
             + ("the requirement's margin lowest" if search.requirement else
                "the objective highest") + "; a run cut short is the worst there is. "
             + (f"Every evaluation has trial 0's velocity noise (seed {seeds.pop()}: common "
                "random numbers), so they differ in the box's point alone. " if len(seeds) == 1
                else "")
             + "The evaluations are chosen by the search, not drawn at random: the rates, "
               "medians and intervals elsewhere on this page are of these evaluations, not "
               "estimates over the box.</p>"]
    parts.append(f"<p><b>Worst: {html.escape(outcome_text(search, worst, status))}, trial "
                 f"{worst_trial}.</b> Replayed (signals kept) from {REPLAY_STUDY} beside this "
                 "page by <code>"
                 + html.escape(replay_command(study_path, controller,
                                              worst_trial, replay_options(search, worst)))
                 + "</code></p>")
    header = ["parameter", "low", "high", f"worst (trial {worst_trial})"]
    if chosen:
        header.append(f"reference (trial {reference_trial})")
    parts.append(html_table(header, point_rows(search, worst, reference)))
    if results.requirements:
        header = ["requirement", "units", f"margin at the worst (trial {worst_trial})"]
        if chosen:
            header.append(f"at the reference (trial {reference_trial})")
        parts += ["<h3>Requirement margins (distance from violation; negative: violated)</h3>",
                  html_table(header + ["lowest over the evaluations", "met/evaluations"],
                             margin_rows(results, search, worst, reference))]
    name = save(sf.search_convergence(results, search), out_dir, "search-convergence", formats)
    parts.append(figure_html(name, f"Convergence: {search.objective} ({search.units}) of each "
                                   "evaluation in the order the search ran them, and the worst "
                                   "so far"))
    parts += signals_part(results, search, study_path, out_dir, label, formats, chosen,
                          status)
    return "".join(parts)
