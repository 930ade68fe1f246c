"""The report's worst cases: per controller, the five worst trials with their draws and the
exact command that replays one.

Worst means a failed run first (diverged, singular, ...: no ITSE), then the largest ITSE summed
over the six axes (m² s + rad² s: a ranking, not a physical quantity; the per-axis values are in
the file). The replay runs `stewartlab simulate` on study.toml, the file's own resolved study
(every default filled in) written beside the report, so it needs nothing but the results file
and gives the same numbers; a search file's trial is replayed as trial 0 with its point fixed
(replay_options), since its draws are the search's, not the study's design's. In study.toml a
sweep variant is a controller of its own (its resolved table holds its controller values, as
the same variant written by hand would), and its replay command sets the variant's plant and
sensor values (--set)."""
import os
import shlex

import numpy as np
import tomli_w

from statistics_section import fmt

WORST_COUNT = 5
REPLAY_STUDY = "study.toml"


# Keys that the study loader writes into a controller's resolved table (the warnings of its
# control period; a sweep variant's base_controller, sweep_keys, sweep_values): not a study
# file's keys.
LOADER_KEYS = ("warnings", "base_controller", "sweep_keys", "sweep_values")


def replay_study(config):
    """The resolved study as a study file: the [sweep] and the loader's keys left out, so that
    each variant is read as the controller of its resolved table."""
    study = {key: value for key, value in config["study"].items() if key != "sweep"}
    study["controllers"] = {
        name: {key: value for key, value in table.items() if key not in LOADER_KEYS}
        for name, table in study["controllers"].items()}
    return study


def write_replay_study(results, out_dir):
    """The file's resolved study as a study file; returns its absolute path."""
    path = os.path.abspath(os.path.join(out_dir, REPLAY_STUDY))
    with open(path, "wb") as stream:
        stream.write(("# The resolved study of " + os.path.abspath(results.path) +
                      " (written by stewartlab-report)\n").encode())
        tomli_w.dump(replay_study(results.config), stream)
    return path


def variant_settings(results, controller):
    """--set KEY=VALUE of a sweep variant's plant and sensor values (its controller values are
    in its table), each written as in the sweep's grid (an integer stays one)."""
    grids = results.config["study"].get("sweep", {})
    settings = []
    for row in results.sweeps[results.sweeps["controller"] == controller].itertuples():
        if not row.key.startswith(("plant.", "sensor.")):
            continue
        value = next(v for v in grids[row.key] if v == row.value)
        settings += ["--set", f"{row.key}={value!r}"]
    return settings


def worst_trials(run, count=WORST_COUNT):
    """Row indices of the worst trials: failed runs first, then by ITSE summed over axes."""
    itse_sum = np.asarray(run["itse"], dtype=float).sum(axis=1)
    failed = run["status"] != "ok"
    badness = np.where(failed | ~np.isfinite(itse_sum), np.inf, itse_sum)
    # Stable on ties (several failures): the earlier trial first.
    order = np.argsort(-badness, kind="stable")
    return order[:count]


def point_settings(search, row):
    """The KEY=VALUE settings that fix a search's evaluation's point: each drawn value as
    `stewartlab search` prints it (repr: the value read back exactly)."""
    return [f"uncertainty.{d.key}={float(value)!r}"
            for d, value in zip(search.box, search.points[row])]


def replay_options(search, row, trial_id=None):
    """The simulate options that pick a trial's realization: `--trial ID` of the study's
    design; for a search's evaluation (a point the search chose, not a draw of the design)
    trial 0, whose noise every evaluation has, with its point fixed by --set
    (point_settings)."""
    if search is None:
        return ["--trial", str(trial_id)]
    return [word for setting in point_settings(search, row) for word in ("--set", setting)]


def replay_command(study_path, controller, trial_id, options, settings=()):
    return " ".join(shlex.quote(p) for p in [
        "stewartlab", "simulate", "--study", study_path, "--controller", controller,
        *settings, *options, "--out", f"replay-{trial_id}.h5"])


def worst_cases_section(results, runs, study_path, html_table, label, search=None):
    """The table of the worst trials; replays from study_path (write_replay_study's)."""
    params = [c for c in results.trials.columns if c not in ("trial_id", "seed")]
    header = (["controller", "rank", "trial", "status", "ITSE summed over axes"]
              + [f"{p} ({results.trial_units[p]})" for p in params] + ["seed", "replay"])
    rows = []
    for controller, run in runs.items():
        settings = variant_settings(results, controller)
        for rank, k in enumerate(worst_trials(run), start=1):
            trial = results.trials.iloc[k]
            trial_id = int(results.trial_ids[k])
            status = run["status"][k]
            rows.append([label(controller), rank, trial_id, status,
                         fmt(float(np.sum(run["itse"][k]))) if status == "ok" else "–"]
                        + [fmt(float(trial[p])) for p in params]
                        + [int(results.trials["seed"].iloc[k]),
                           replay_command(study_path, controller, trial_id,
                                          replay_options(search, k, trial_id), settings)])
    return (f"<h2>Worst trials per controller (at most {WORST_COUNT})</h2>"
            "<p>Failed runs first, then the largest ITSE summed over the six axes. Each replay "
            f"command runs the trial again, signals kept, from {REPLAY_STUDY} (this file's "
            "resolved study, beside this page).</p>" + html_table(header, rows))
