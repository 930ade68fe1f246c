"""`stewartlab export F.h5 --csv DIR`: a results file's tidy tables as CSV, for work outside
Python (R, a spreadsheet, MATLAB's readtable). The tables are stewartlab.results' own:

  runs.csv       trial_id, controller, law, status, metric, axis, value, units (one row per
                 trial, controller, metric and axis or leg; axis empty for one value per run)
  outcomes.csv   trial_id, controller, law, status, message (one row per run)
  trials.csv     trial_id, seed, every drawn parameter
  sweeps.csv     controller, base_controller, key, value (sweep files only)
  units.csv      file, column, units: the units of trials.csv's and the time series' columns
  config.toml    the resolved study and model, as the file holds it
  timeseries/trial-<ID>.csv   with --timeseries: each kept trial's signals (one row per
                 controller and sample; stewartlab.results' timeseries)

Exit codes: 0 written; 2 invalid input (not a results file of format version 2, a damaged file,
a --csv that cannot be a folder); 1 a failure while writing.
"""
import argparse
import os
import stat
import sys

import pandas as pd

from . import results as sr


def prepare_dir(path):
    if os.path.exists(path) and not os.path.isdir(path):
        raise sr.InputError(f"--csv {path}: is a file, not a folder")
    try:
        os.makedirs(path, exist_ok=True)
    except OSError as err:
        raise sr.InputError(f"--csv {path}: cannot create the folder: {err.strerror}") from err
    if not os.access(path, os.W_OK | os.X_OK):
        raise sr.InputError(f"--csv {path}: cannot write in the folder (read-only)")


def write_whole(target, write_file):
    """Runs write_file(), which writes `target`, so that no part of a file is left: a failure
    (a full disk) removes what was written and says which file and why. A `target` that exists
    as anything but a regular file (a FIFO would block, a link would write elsewhere) is
    refused, untouched."""
    if os.path.lexists(target) and not stat.S_ISREG(os.lstat(target).st_mode):
        raise sr.InputError(f"{target}: exists and is not a regular file (a link, a FIFO, a "
                            f"device or a folder): remove it or export into another folder")
    try:
        write_file()
    except OSError as err:
        if os.path.lexists(target):
            os.remove(target)
        raise OSError(f"{target}: writing failed: {err.strerror or err}; the partial file was "
                      f"removed") from err


def export_csv(path, out_dir, timeseries=False):
    """Writes the tables of `path` into out_dir; returns the files written."""
    r = sr.open(path)
    prepare_dir(out_dir)
    written = []

    def write(frame, name):
        target = os.path.join(out_dir, name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        write_whole(target, lambda: frame.to_csv(target, index=False, float_format="%.17g"))
        written.append(target)

    write(r.runs, "runs.csv")
    write(r.outcomes, "outcomes.csv")
    write(r.trials, "trials.csv")
    if not r.sweeps.empty:
        write(r.sweeps, "sweeps.csv")
    units = [{"file": "trials.csv", "column": c, "units": u} for c, u in r.trial_units.items()]
    if timeseries:
        for trial in r.timeseries_trials:
            write(r.timeseries(trial), os.path.join("timeseries", f"trial-{trial}.csv"))
        units += [{"file": "timeseries/trial-<ID>.csv", "column": c, "units": u}
                  for c, u in r.timeseries_units.items()]
    write(pd.DataFrame(units), "units.csv")
    config = os.path.join(out_dir, "config.toml")

    def write_config():
        with open(config, "w", encoding="utf-8") as stream:
            stream.write(r.attrs["config"])
    write_whole(config, write_config)
    written.append(config)
    return written


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="stewartlab export",
        description="A results file's tidy tables as CSV files (runs.csv, outcomes.csv, "
                    "trials.csv, units.csv, config.toml; sweeps.csv for a sweep; with "
                    "--timeseries, timeseries/trial-<ID>.csv per kept trial).")
    parser.add_argument("results", help="results file (HDF5) written by stewartlab")
    parser.add_argument("--csv", required=True, metavar="DIR",
                        help="folder to write the CSV files into (created if missing)")
    parser.add_argument("--timeseries", action="store_true",
                        help="also write the signals of every trial that kept them")
    args = parser.parse_args(argv)
    written = []
    code = sr.run_on_file("stewartlab export", args.results,
                          lambda: written.extend(export_csv(args.results, args.csv,
                                                            args.timeseries)))
    if code == 0:
        print(f"wrote {len(written)} files into {args.csv}")
    return code


if __name__ == "__main__":
    sys.exit(main())
