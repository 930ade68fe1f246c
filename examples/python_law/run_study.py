#!/usr/bin/env python3
"""Runs examples/python_law/study.toml, whose controllers include the Python law of leg_pid.py,
into a results file, and plots each controller's Z error from it.

    python3 examples/python_law/run_study.py --out python_law.h5 --plot python_law.png
"""
import argparse
import os

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import leg_pid  # noqa: E402  (beside this file)
import stewartlab as sl  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", required=True, help="results file to write (HDF5)")
    parser.add_argument("--plot", required=True, help="figure to write (PNG)")
    parser.add_argument("--threads", type=int, default=0, help="worker threads (0: one per core)")
    args = parser.parse_args()

    leg_pid.register("py_leg_pid")  # before the study is loaded: it names the law
    study = sl.load_study(os.path.join(HERE, "study.toml"))
    sl.run_study(study, args.out, threads=args.threads, overwrite=True)
    with h5py.File(args.out, "r") as f:
        for c in study.controllers:  # trial 0's ITSE summed over the axes, from the file
            itse = f[f"runs/{c['name']}/itse"][0]
            print(f"{c['name']:16} {c['law']:16} ITSE sum {itse.sum():.3e}")
        t = f["timeseries/t"][0]
        fig, ax = plt.subplots(figsize=(8, 3.5), constrained_layout=True)
        # Dashed over solid: the Python leg_pid lies on the C++ one.
        for name, style in zip(f.attrs["controllers"], ("--", "-", "-")):
            ax.plot(t, 1e3 * f[f"timeseries/{name}/e"][0, :, 2], style, label=name,
                    zorder=3 if style == "--" else 2)
        ax.set_xlabel("t (s)")
        ax.set_ylabel("Z error (mm)")
        ax.set_title("Z tracking error, the 15 kN pulse at 2 s")
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0))  # outside the data
        fig.savefig(args.plot, dpi=120)


if __name__ == "__main__":
    main()
