"""stewartlab-report on a worst-case search's file (`stewartlab search`): the page has a search
section whose convergence figure plots the file's objective values (read here with h5py, apart
from stewartlab.search) and their running worst, whose worst and reference evaluations are the
ones the file gives, whose replay command runs the worst again to the same value, and whose
signals figure is there when the worst kept its signals and replaced by a note when not. (That
a study's file has no such section: python.report.)

Run by ctest with STEWARTLAB_CLI and STEWARTLAB_SOURCE_DIR set."""
import html
import os
import re
import shlex
import subprocess
import sys

import h5py
import matplotlib
import numpy as np

from results_support import REPORT, SOURCE, TempDirTest, run
from test_report import assert_not_blank, page

matplotlib.use("Agg")
sys.path.insert(0, os.path.join(SOURCE, "python"))
import stewartlab.figures as sf  # noqa: E402
import stewartlab.results as sr  # noqa: E402
import stewartlab.search as ss  # noqa: E402

ROBUSTNESS = os.path.join(SOURCE, "studies", "robustness.toml")
# The robustness study's box (d = 4) on a one-second run, with two requirements.
STUDY = f"""extends = "{ROBUSTNESS}"
name = "search-report"
[run]
duration = 1.0
[requirements.tracking]
signal = "e"
axes = ["X", "Y", "Z"]
below = 0.02
during = [0.5, 1.0]
[requirements.force]
signal = "force"
below = 30000.0
"""
BOX = {"friction_coeff": (500.0, 1500.0), "payload_mass": (0.0, 300.0),
       "noise_std_scale": (0.5, 3.0), "leg_mass_scale": (0.7, 1.3)}
SECTION = "Worst-case search"


def h5_objective(path, objective):
    """Per evaluation, the objective's value as `stewartlab search` defines it, from h5py."""
    with h5py.File(path, "r") as f:
        g = f["runs/tsmc_prototype"]
        if objective == "itse":
            return g["itse"][:, :3].sum(axis=1)
        names = [str(n) for n in g["requirement_margin"].attrs["columns"]]
        return g["requirement_margin"][:, names.index(objective)]


def line_data(fig, gid):
    line = next(a for ax in fig.axes for a in ax.get_lines() if a.get_gid() == gid)
    return np.asarray(line.get_xdata(), dtype=float), np.asarray(line.get_ydata(), dtype=float)


def report(results, out):
    done = subprocess.run([REPORT, results, "--out", out], capture_output=True, text=True,
                          timeout=600)
    assert done.returncode == 0, done.stderr
    return page(out)


class SearchReportTest(TempDirTest):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.study = cls.write("search-report.toml", STUDY)
        common = ["--law", "tsmc_prototype", "--budget", "12", "--plant", "task_space",
                  "--quiet"]
        # The tracking margin, every evaluation's signals kept.
        cls.margin = cls.path("margin.h5")
        done = run("search", cls.study, "--objective", "requirement", "tracking", *common,
                   "--set", "timeseries=-1", "--out", cls.margin)
        assert done.returncode == 0, done.stderr
        # ITSE, no signals kept.
        cls.itse = cls.path("itse.h5")
        done = run("search", cls.study, "--objective", "itse", *common, "--set",
                   "timeseries=0", "--out", cls.itse)
        assert done.returncode == 0, done.stderr
        cls.margin_page = report(cls.margin, cls.path("margin-report"))
        cls.itse_page = report(cls.itse, cls.path("itse-report"))

    def test_the_convergence_figure_plots_the_files_objective_values(self):
        for path, objective, lowest in ((self.margin, "tracking", True),
                                        (self.itse, "itse", False)):
            with self.subTest(objective=objective):
                expected = h5_objective(path, objective)
                self.assertEqual(expected.size, 12)
                results = sr.open(path)
                fig = sf.search_convergence(results, ss.read(results))
                x, y = line_data(fig, "evaluations")
                np.testing.assert_array_equal(x, np.arange(12))
                np.testing.assert_array_equal(y, expected)
                x, y = line_data(fig, "running worst")
                running = [min(expected[:k + 1]) if lowest else max(expected[:k + 1])
                           for k in range(12)]
                np.testing.assert_array_equal(y, running)
                self.assertEqual(sf.problems(fig), [])
                label = fig.axes[0].get_ylabel()
                self.assertEqual(label, "margin of requirement tracking (m)" if lowest
                                 else "itse (m^2 s)")

    def test_the_section_names_the_worst_and_the_reference_at_the_centre_or_nearest(self):
        margins = h5_objective(self.margin, "tracking")
        worst = int(np.argmin(margins))
        with h5py.File(self.margin, "r") as f:
            unit = np.column_stack([(f["trials/params"][k][:] - low) / (high - low)
                                    for k, (low, high) in BOX.items()])
        distance = np.linalg.norm(unit - 0.5, axis=1)
        distance[worst] = np.inf
        reference = int(np.argmin(distance))
        text = html.unescape(self.margin_page)
        self.assertIn(f"{SECTION}: TSMC prototype, objective tracking (m)", text)
        self.assertIn("Worst: tracking = ", text)
        self.assertIn(f"<th>worst (trial {worst})</th><th>reference (trial {reference})</th>",
                      text)
        self.assertIn("the kept evaluation nearest to it", text)
        self.assertIn(f"<td>tracking</td><td>m</td><td>{margins[worst]:.3g}</td>"
                      f"<td>{margins[reference]:.3g}</td>", text)
        for name in ("search-convergence.png", "search-signals.png"):
            self.assertIn(f"src='{name}'", text)
            assert_not_blank(self, self.path(os.path.join("margin-report", name)))
        results = sr.open(self.margin)
        fig = sf.worst_beside_reference(results, ss.read(results), worst, reference,
                                        ("worst", "reference"), title="t")
        self.assertEqual(sf.problems(fig), [])

    def test_the_replay_command_runs_the_worst_again(self):
        for path, text, objective in ((self.margin, self.margin_page, "tracking"),
                                      (self.itse, self.itse_page, "itse")):
            with self.subTest(objective=objective):
                command = re.search(r"<b>Worst: .*?<code>(.*?)</code>", text).group(1)
                words = shlex.split(html.unescape(command))
                self.assertEqual(words[:2], ["stewartlab", "simulate"])
                self.assertNotIn("--trial", words)
                words[-1] = self.path(f"replay-{objective}.h5")
                done = run(*words[1:])
                self.assertEqual(done.returncode, 0, done.stderr)
                values = h5_objective(path, objective)
                worst = values.min() if objective == "tracking" else values.max()
                self.assertEqual(h5_objective(words[-1], objective)[0], worst)
                # The worst trials' table replays an evaluation by its point too: `--trial K`
                # of the study would draw the study's trial K, not the search's point.
                table = html.unescape(text[text.index("<h2>Worst trials"):])
                commands = re.findall(r"stewartlab simulate [^<]*", table)
                self.assertEqual(len(commands), 5)
                for command in commands:
                    self.assertNotIn("--trial", command)
                    self.assertIn("--set uncertainty.friction_coeff=", command)

    def test_a_worst_without_signals_is_said_so(self):
        text = html.unescape(self.itse_page)
        self.assertIn(f"{SECTION}: TSMC prototype, objective itse (m^2 s)", text)
        self.assertIn("signals (trial", text)
        self.assertIn("are not in this file", text)
        self.assertNotIn("search-signals.png", text)
        self.assertFalse(os.path.exists(self.path(os.path.join("itse-report",
                                                               "search-signals.png"))))
        assert_not_blank(self, self.path(os.path.join("itse-report", "search-convergence.png")))
