"""stewartlab-report on a worst-case search's file (`stewartlab search`): the page has a search
section whose convergence figure plots the file's objective values (read here with h5py, apart
from stewartlab.search) and their running worst, whose worst and reference evaluations are the
ones the file gives, whose replay command runs the worst again to the same value, and whose
signals figure is there when the worst kept its signals, and when not is drawn from the
report's own re-run of the worst (the compiled bindings) whose signals are the evaluation's, or
replaced by a note saying why. (That a study's file has no such section: python.report.)

Run by ctest with STEWARTLAB_CLI and STEWARTLAB_SOURCE_DIR set, and, in a build with the
bindings, STEWARTLAB_BUILD_DIR and PYTHONPATH naming its python/ (the bindings then must be
importable: the report's re-run is tested, not skipped)."""
import dataclasses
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
sys.path.insert(0, os.path.join(SOURCE, "apps", "report"))
import stewartlab  # noqa: E402
import stewartlab.figures as sf  # noqa: E402
import stewartlab.results as sr  # noqa: E402
import stewartlab.search as ss  # noqa: E402
import search_section  # noqa: E402
import worst_rerun  # noqa: E402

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
KEPT = 2  # evaluations whose signals the file of `cls.few` keeps
RERUN_SAID = "This report re-ran it in its own process, through the compiled bindings"
BINDINGS_EXPECTED = "STEWARTLAB_BUILD_DIR" in os.environ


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
        # The same search, the signals of its first KEPT evaluations kept.
        cls.few = cls.path("few.h5")
        done = run("search", cls.study, "--objective", "requirement", "tracking", *common,
                   "--set", f"timeseries={KEPT}", "--out", cls.few)
        assert done.returncode == 0, done.stderr
        cls.margin_page = report(cls.margin, cls.path("margin-report"))
        cls.itse_page = report(cls.itse, cls.path("itse-report"))
        cls.few_page = report(cls.few, cls.path("few-report"))

    def signals_of(self, results, trial):
        return results.timeseries(trial, ["tsmc_prototype"]).drop(columns="trial_id")

    def assert_same_signals(self, rerun, kept):
        """Two signal tables of one evaluation: the same columns and samples, values equal to
        rounding."""
        self.assertEqual(list(rerun.columns), list(kept.columns))
        self.assertGreater(len(kept), 100)
        self.assertEqual(len(rerun), len(kept))
        for column in kept.columns:
            if column != "controller":
                np.testing.assert_allclose(rerun[column], kept[column], rtol=1e-12,
                                           atol=1e-12, err_msg=column)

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

    def test_a_worst_beyond_the_kept_ones_is_re_run_by_the_report(self):
        values = h5_objective(self.few, "tracking")
        # The same evaluations as the file that kept every evaluation's signals.
        np.testing.assert_array_equal(values, h5_objective(self.margin, "tracking"))
        worst = int(np.argmin(values))
        results = sr.open(self.few)
        self.assertEqual(results.timeseries_trials, list(range(KEPT)))
        self.assertGreaterEqual(worst, KEPT, "the worst is among the kept: nothing to re-run")
        text = html.unescape(self.few_page)
        self.assertIn(f"The worst evaluation's signals (trial {worst}) are not in this file",
                      text)
        out = self.path("few-report")
        self.assertEqual([f for f in os.listdir(out) if f.endswith(".h5")], [])
        if BINDINGS_EXPECTED:
            self.assertTrue(stewartlab.HAVE_BINDINGS, "a build with the bindings, and "
                            "stewartlab._core is not importable: check PYTHONPATH")
        if not stewartlab.HAVE_BINDINGS:  # the page keeps the warning
            self.assertIn("The report re-runs it to show them when the compiled bindings "
                          "(<code>stewartlab._core</code>) are importable, and they are not.",
                          text)
            self.assertNotIn("search-signals.png", text)
            return
        self.assertIn(f"{RERUN_SAID}, as the replay command above does (which writes them "
                      f"to replay-{worst}.h5); the re-run is the evaluation: its tracking = ",
                      text)
        self.assertIn(f"(trial {worst}, re-run by the report) beside the reference's", text)
        self.assertIn("src='search-signals.png'", text)
        assert_not_blank(self, os.path.join(out, "search-signals.png"))

    def test_the_re_runs_signals_are_the_evaluations(self):
        if not stewartlab.HAVE_BINDINGS:
            self.assertFalse(BINDINGS_EXPECTED, "a build with the bindings, and "
                             "stewartlab._core is not importable: check PYTHONPATH")
            self.skipTest("no compiled bindings: the report does not re-run (the page test)")
        results = sr.open(self.few)
        search = ss.read(results)
        every = sr.open(self.margin)
        worst = int(search.trial_ids[search.worst])
        study = self.path(os.path.join("few-report", "study.toml"))
        with worst_rerun.rerun_worst(study, search, "ok") as rerun:
            self.assertEqual(rerun.problem, "")
            self.assertEqual((rerun.value, rerun.status), (search.values[search.worst], "ok"))
            self.assertEqual(rerun.results.timeseries_trials, [0])
            self.assert_same_signals(self.signals_of(rerun.results, 0),
                                     self.signals_of(every, worst))
            # The figure's worst lines are the re-run's, the reference's the file's.
            names = ("worst", "reference")
            drawn = sf.worst_beside_reference(results, search, 0, 1, names,
                                              worst_results=rerun.results)
            self.assertEqual(sf.problems(drawn), [])
            kept = sf.worst_beside_reference(every, search, worst, 1, names)
            for a, b in zip(drawn.axes, kept.axes):
                for line_a, line_b in zip(a.get_lines(), b.get_lines()):
                    np.testing.assert_allclose(line_a.get_xydata(), line_b.get_xydata(),
                                               rtol=1e-12, atol=1e-12)
            folder = os.path.dirname(rerun.results.path)
            self.assertTrue(os.path.exists(folder))
        self.assertFalse(os.path.exists(folder), "the re-run's temporary folder is left")

    def test_a_re_run_that_is_not_the_evaluation_is_said_and_not_shown(self):
        if not stewartlab.HAVE_BINDINGS:
            self.skipTest("no compiled bindings: the report does not re-run")
        results = sr.open(self.few)
        search = ss.read(results)
        row = search.worst
        # The file's worst a little lower than the run gives (still the worst).
        values = search.values.copy()
        values[row] -= 1e-9 * abs(values[row])
        wrong = dataclasses.replace(search, values=values)
        out = self.path("wrong-report")
        os.mkdir(out)
        study = self.path(os.path.join("few-report", "study.toml"))
        chosen = search_section.reference_evaluation(wrong, results.timeseries_trials, row)
        parts = search_section.signals_part(results, wrong, study, out, str, ["png"], chosen,
                                            results.status(search.controller))
        text = html.unescape("".join(parts))
        self.assertIn("<p class='warn'>", text)
        self.assertIn(f"This report re-ran it to show them, but the re-run's tracking is "
                      f"{float(search.values[row])!r} m (status ok), the file's {float(values[row])!r} m "
                      "(status ok): it is not the search's evaluation; its signals are not "
                      "shown.", text)
        self.assertNotIn("search-signals", text)
        self.assertEqual(os.listdir(out), [])
        # A re-run that cannot run says why.
        with worst_rerun.rerun_worst(self.path("none.toml"), search, "ok") as rerun:
            self.assertIsNone(rerun.results)
            self.assertIn("the re-run failed: ", rerun.problem)
            self.assertIn("none.toml", rerun.problem)
