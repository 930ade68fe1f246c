"""stewartlab-report: a results file (HDF5) turned into a report a researcher reads at a glance.

    stewartlab-report results/paper.h5 --out report/paper

Writes DIR/index.html with PNG figures beside it:
  errors.png      the paper's three laws' position/orientation errors, one panel per axis (the
                  paper's Fig. 2) for one trial;
  forces.png      their actuator forces, one row per law with a zoom around the pulse (Fig. 3);
  errors-baselines.png, forces-baselines.png   the same for the other laws;
  itse.png        ITSE per axis and controller (with the paper's Table 1 for the paper study);
  robustness.png  with several trials: ITSE spread per controller and against each sampled
                  parameter;
  sensitivity.png with several trials: tornado plot of each drawn parameter's PRCC with ITSE;
  itse-ecdf.png   with several trials: empirical CDFs of ITSE, one panel per axis.
With several trials the page also holds ITSE's median, IQR, 5th/95th percentiles and failure
rate (Wilson 95 %) per law and axis, paired comparisons against a reference law (--reference:
win rate, median ratio with a seeded bootstrap interval, Wilcoxon p) and the sensitivity table.
Exit codes: 0 written; 2 invalid input (not a stewartlab results file of format version 2, a
damaged or cut file, an unknown trial or --reference, an --out that cannot be a folder); 1 a failure while
reading or writing (a checksum failure, a folder that turned unwritable).
"""
import argparse
import csv
import ctypes
import html
import os
import subprocess
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# The stewartlab package from the same checkout (python/ beside apps/), so that the report runs
# from the source tree without an install.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from signal_figures import PAPER_LAWS, label, signal_figures  # noqa: E402
from statistics_section import AXES, ITSE_UNITS, fmt, statistics_section  # noqa: E402
DEFAULT_PAPER_TABLE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                   "data", "paper-table1.csv")


class InputError(Exception):
    pass


FORMAT_VERSION = 2


class DamagedError(Exception):
    pass


def hdf5_library():
    """The HDF5 C library h5py uses (already loaded in this process)."""
    with open("/proc/self/maps") as maps:
        for line in maps:
            path = line.split()[-1]
            name = os.path.basename(path)
            if name.startswith("libhdf5") and "_hl" not in name and ".so" in name:
                return ctypes.CDLL(path)
    return None


def open_swmr(path):
    """Opens as a single-writer/multiple-reader reader, with few metadata read attempts: HDF5's
    default (100, each waiting twice as long) never ends on a damaged file."""
    fapl = h5py.h5p.create(h5py.h5p.FILE_ACCESS)
    library = hdf5_library()
    if library is not None:
        library.H5Pset_metadata_read_attempts(ctypes.c_int64(fapl.id), ctypes.c_uint(24))
    fid = h5py.h5f.open(os.fsencode(path), h5py.h5f.ACC_RDONLY | h5py.h5f.ACC_SWMR_READ, fapl)
    return h5py.File(fid)


def open_results(path):
    """Opens a results file as a single-writer/multiple-reader reader (a running study's file,
    or one left by a killed study, opens too)."""
    if not os.path.exists(path):
        raise InputError(f"{path}: no such file")
    if os.path.isdir(path):
        raise InputError(f"{path}: is a directory, not a results file")
    try:
        f = h5py.File(path, "r")
    except OSError as err:
        try:  # a running study's file, or one whose writer was killed
            f = open_swmr(path)
        except OSError:
            raise InputError(f"{path}: not a readable HDF5 file ({err})") from err
    try:
        if f.attrs.get("format") != "stewartlab-results":
            raise InputError(f"{path}: not a stewartlab results file (no format attribute "
                             "'stewartlab-results')")
        version = int(f.attrs.get("format_version", 0))
        if version != FORMAT_VERSION:
            raise InputError(f"{path}: results format version {version}; this report reads "
                             f"version {FORMAT_VERSION} (run the study again to write one)")
    except BaseException:
        f.close()
        raise
    return f


def read_paper_table(path):
    """data/paper-table1.csv: axis -> {law: ITSE}."""
    table = {}
    with open(path, newline="") as stream:
        rows = [row for row in csv.reader(stream) if row and not row[0].startswith("#")]
    header = rows[0]
    for row in rows[1:]:
        table[row[0]] = {law: float(value) for law, value in zip(header[1:], row[1:])}
    return table


def disturbance_window(f, row):
    """(start, end) of the force pulse of a kept trial, from its stored signal, or None."""
    t = f["timeseries/t"][row]
    active = np.any(f["timeseries/disturbance"][row] != 0, axis=1)
    if not active.any():
        return None
    return float(t[active][0]), float(t[active][-1])


def controllers_of(f, chosen=None):
    """The controllers in the study file's order, or those `chosen` (checked) in that order."""
    present = [str(c) for c in f.attrs["controllers"]]
    if not chosen:
        return present
    unknown = [c for c in chosen if c not in present]
    if unknown:
        raise InputError(f"--controllers: no controller {', '.join(unknown)} in the file "
                         f"(it has: {', '.join(present)})")
    return list(chosen)


def trial_count(f):
    """Whole trials: a running or killed study's file may hold a part of the next one."""
    return f["trials/id"].shape[0]


def run_table(f, controllers):
    """controller -> dict of arrays over the whole trials."""
    n = trial_count(f)
    runs = {}
    for controller in controllers:
        g = f["runs"][controller]
        runs[controller] = {name: g[name][:n] for name in g}
        if runs[controller]["itse"].shape[0] != n:
            raise DamagedError(f"/runs/{controller} holds fewer rows than /trials/id")
    return runs


def plot_itse(runs, paper, out_path):
    controllers = list(runs)
    fig, axes = plt.subplots(1, 6, figsize=(14, 4))
    width = 0.8 / (len(controllers) + (1 if paper else 0))
    for k, ax in enumerate(axes):
        for c, controller in enumerate(controllers):
            ok = runs[controller]["status"] == 0
            values = runs[controller]["itse"][ok, k]
            median = np.median(values) if values.size else np.nan
            ax.bar(c * width, median, width, label=label(controller))
        if paper:
            for c, law in enumerate(PAPER_LAWS):
                if law in runs:
                    ax.plot(controllers.index(law) * width, paper[AXES[k]][law], "k_",
                            markersize=14, markeredgewidth=2,
                            label="paper, Table 1" if c == 0 else None)
        ax.set_yscale("log")
        ax.set_title(AXES[k])
        ax.set_ylabel(f"ITSE ({ITSE_UNITS[k]})")
        ax.set_xticks([])
        ax.grid(True, axis="y", alpha=0.3)
    handles, names = axes[0].get_legend_handles_labels()
    fig.legend(handles, names, loc="lower center", ncol=min(len(names), 6), frameon=False)
    fig.suptitle("ITSE over the run (median over ok trials; black: the paper's Table 1)"
                 if paper else "ITSE over the run (median over ok trials)")
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    fig.savefig(out_path, dpi=110)
    plt.close(fig)


def plot_robustness(f, runs, out_path):
    n = trial_count(f)
    params = {name: f["trials/params"][name][:n] for name in f["trials/params"]}
    varying = {n: v for n, v in params.items() if np.ptp(v) > 0}
    units = {n: f["trials/params"][n].attrs.get("units", "") for n in params}
    columns = 1 + len(varying)
    fig, axes = plt.subplots(1, columns, figsize=(4.2 * columns, 4), squeeze=False)
    controllers = list(runs)
    position_itse = {c: runs[c]["itse"][:, :3].sum(axis=1) for c in controllers}
    ax = axes[0, 0]
    ax.boxplot([position_itse[c][runs[c]["status"] == 0] for c in controllers],
               labels=[label(c) for c in controllers])
    ax.set_yscale("log")
    ax.set_ylabel("ITSE X+Y+Z (m² s)")
    ax.set_title("spread over trials (ok runs)")
    ax.tick_params(axis="x", labelrotation=30, labelsize=7)
    for j, (name, values) in enumerate(varying.items(), start=1):
        ax = axes[0, j]
        for c in controllers:
            ok = runs[c]["status"] == 0
            ax.scatter(values[ok], position_itse[c][ok], s=10, label=label(c))
            failed = ~ok
            if failed.any():
                ax.scatter(values[failed], np.full(failed.sum(), np.nanmax(position_itse[c])),
                           marker="x", color="red")
        ax.set_yscale("log")
        ax.set_xlabel(f"{name} ({units[name]})")
        ax.set_ylabel("ITSE X+Y+Z (m² s)")
        ax.set_title(f"against {name} (x: failed)")
    if varying:
        handles, names = axes[0, -1].get_legend_handles_labels()
        fig.legend(handles, names, loc="lower center", ncol=min(len(names), 6), frameon=False)
    fig.tight_layout(rect=(0, 0.07 if varying else 0, 1, 1))
    fig.savefig(out_path, dpi=110)
    plt.close(fig)


def summary_rows(runs, mapping):
    rows = []
    for controller, r in runs.items():
        status = r["status"]
        ok = status == 0
        counts = ", ".join(f"{mapping.get(int(s), s)}: {int((status == s).sum())}"
                           for s in np.unique(status))

        def med(values):
            return float(np.median(values)) if values.size else np.nan

        rows.append([label(controller), counts]
                    + [fmt(med(r["itse"][ok, k])) for k in range(6)]
                    + [fmt(med(r["max_abs_error_final"][ok].max(axis=1)) if ok.any() else np.nan),
                       fmt(med(r["peak_force"][ok].max(axis=1)) if ok.any() else np.nan),
                       fmt(med(r["s_bound_final"][ok])), fmt(med(r["theory_delta"][ok])),
                       fmt(med(r["theory_t1"][ok])), fmt(med(r["wall_time"]))])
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


def write_report(path, out_dir, trial, paper_table_path, chosen=None, reference=None):
    with open_results(path) as f:
        prepare_out_dir(out_dir)
        ids = [int(i) for i in f["trials/id"][:]]
        if not ids:
            raise InputError(f"{path}: holds no finished trial yet")
        kept = min(len(ids), f["timeseries/trial_id"].shape[0])
        kept_ids = [int(i) for i in f["timeseries/trial_id"][:kept]]
        if trial is None:
            trial = kept_ids[0] if kept_ids else None
        elif trial not in kept_ids:
            raise InputError(f"{path}: no signals of trial {trial} (trials with signals: "
                             f"{kept_ids})")
        row = kept_ids.index(trial) if trial is not None else None
        controllers = controllers_of(f, chosen)
        runs = run_table(f, controllers)
        if reference is None:
            reference = controllers[0]
        elif reference not in runs:
            raise InputError(f"--reference {reference}: not a controller of {path} (its "
                             f"controllers: {', '.join(runs)})")
        study = f.attrs.get("study", "")
        # Beside the paper's Table 1 like the paper: one simulation with its three laws.
        has_laws = all(law in runs for law in PAPER_LAWS)
        paper = read_paper_table(paper_table_path) if (
            has_laws and len(ids) == 1 and paper_table_path
            and os.path.exists(paper_table_path)) else None
        window = disturbance_window(f, row) if row is not None else None
        figures = []
        if trial is not None:
            figures += signal_figures(f, row, trial, controllers, out_dir, window)
        plot_itse(runs, paper, os.path.join(out_dir, "itse.png"))
        figures.append(("itse.png", "ITSE per axis"))
        if len(ids) > 1:
            plot_robustness(f, runs, os.path.join(out_dir, "robustness.png"))
            figures.append(("robustness.png", "Robustness over the trials"))

        first = controllers[0]
        mapping = {code: name for name, code in
                   h5py.check_enum_dtype(f["runs"][first]["status"].dtype).items()}
        header = (["controller", "runs"] + [f"ITSE {a} ({u})" for a, u in zip(AXES, ITSE_UNITS)]
                  + ["final max |e| (m, rad)", "peak force (N)", "measured max ||s||, final",
                     "Δ (Thm. 1)", "t1 (s, Thm. 1)", "wall time (s)"])
        sections = [f"<h2>Summary over {len(ids)} trial(s) (medians of ok runs)</h2>",
                    html_table(header, summary_rows(runs, mapping))]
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
            n = trial_count(f)
            group = f["trials/params"]
            params = {name: group[name][:n] for name in group}
            units = {name: str(group[name].attrs.get("units", "")) for name in group}
            text, more = statistics_section(runs, params, units, reference, label, html_table,
                                            out_dir)
            sections.append(text)
            figures += more
        planned = int(f.attrs["trials_planned"])
        complete = len(ids) == planned
        banner = "" if complete else (
            f"<p class='warn'>Incomplete: {len(ids)} of {planned} trials are in the file "
            "(the study was stopped or is still running).</p>")
        images = "".join(f"<h2>{html.escape(t)}</h2><img src='{name}' alt='{html.escape(t)}'>"
                         for name, t in figures)
        page = f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>stewartlab report: {html.escape(study)}</title>
<style>body{{font-family:sans-serif;max-width:1200px;margin:2em auto}}
table{{border-collapse:collapse;font-size:0.85em}}td,th{{border:1px solid #ccc;padding:3px 6px}}
img{{max-width:100%}}.warn{{background:#fdd;padding:0.5em}}</style></head><body>
<h1>stewartlab report: study “{html.escape(study)}”</h1>
<p>From {html.escape(os.path.abspath(path))}: stewartlab {html.escape(str(f.attrs.get('stewartlab_version', '')))},
revision {html.escape(str(f.attrs.get('git_revision', '')))}, created {html.escape(str(f.attrs.get('created_utc', '')))},
seed {int(f.attrs.get('seed', 0))}.</p>
{banner}{''.join(sections)}{images}
</body></html>
"""
        with open(os.path.join(out_dir, "index.html"), "w", encoding="utf-8") as stream:
            stream.write(page)
    return os.path.join(out_dir, "index.html")


def verify(path):
    """Reads every dataset and attribute of the file (checksums included); raises on damage."""
    with open_results(path) as f:
        def read(name, obj):
            for key in obj.attrs:
                obj.attrs[key]
            if isinstance(obj, h5py.Dataset):
                obj[()]
        read("/", f)
        f.visititems(read)


def verify_in_child(path):
    """Damage that HDF5 does not catch can crash the process reading it: verify in a child
    first, so that a crash is reported as damage, not as this tool's."""
    done = subprocess.run([sys.executable, os.path.abspath(__file__), "--verify-only", path],
                          capture_output=True, text=True)
    if done.returncode < 0:
        raise InputError(f"{path}: damaged: reading it crashed the HDF5 library "
                         f"(signal {-done.returncode})")
    if done.returncode != 0:
        raise InputError(done.stderr.strip().removeprefix("stewartlab-report: error: ")
                         or f"{path}: damaged")


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) == 2 and argv[0] == "--verify-only":
        try:
            verify(argv[1])
        except InputError as err:
            print(f"stewartlab-report: error: {err}", file=sys.stderr)
            return 2
        except Exception as err:  # noqa: BLE001 - whatever h5py raises, the file is damaged
            print(f"stewartlab-report: error: {argv[1]}: damaged ({err})", file=sys.stderr)
            return 2
        return 0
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
    args = parser.parse_args(argv)
    try:
        verify_in_child(args.results)
        chosen = [c for c in args.controllers.split(",") if c] if args.controllers else None
        index = write_report(args.results, args.out, args.trial, args.paper_table, chosen,
                             args.reference)
    except InputError as err:
        print(f"stewartlab-report: error: {err}", file=sys.stderr)
        return 2
    except (DamagedError, KeyError, IndexError, ValueError, TypeError, RuntimeError) as err:
        print(f"stewartlab-report: error: {args.results}: damaged or incomplete results file "
              f"({type(err).__name__}: {err})", file=sys.stderr)
        return 2
    except OSError as err:
        # h5py reports damaged data (a failed checksum or inflate) as OSError; writing a figure
        # into a folder that turned unwritable too.
        print(f"stewartlab-report: error: {err}", file=sys.stderr)
        return 1
    print(f"wrote {index}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
