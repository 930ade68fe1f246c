"""[requirements] end to end: margins recorded in the results file equal the STL margins computed
here, independently, from the run's own signals (logged at every control instant), for a
requirement that passes, one that fails and one set on the boundary; the summary of `info` and
the report's cells agree; bad specifications are exit 2 naming the key.

Run by ctest with STEWARTLAB_CLI and STEWARTLAB_SOURCE_DIR set."""
import html
import os
import subprocess
import sys

import h5py
import numpy as np

from results_support import PLATE_STUDY, REPORT, SOURCE, TempDirTest, run

sys.path.insert(0, os.path.join(SOURCE, "python"))
sys.path.insert(0, os.path.join(SOURCE, "apps", "report"))
import stewartlab.results as sr  # noqa: E402
from stewartlab_report import label  # noqa: E402
from summary_table import REQUIREMENT_HEADER, requirement_rows  # noqa: E402

# The plate study at full log rate (the signals are the control grid), with a force pulse.
STUDY = f'''extends = "{PLATE_STUDY}"
name = "requirements"
trials = 3
[run]
log_rate = 1000.0
[plant.disturbance]
magnitude = 2000.0
start = 0.05
end = 0.08
'''

REQUIREMENTS = '''
[requirements.tracking]
signal = "e"
axes = ["X", "Y", "Z"]
below = {tracking}
during = [0.1, 0.2]
[requirements.angles]
signal = "e"
axes = ["alpha", "beta", "gamma"]
below = 1.0
[requirements.force]
signal = "force"
below = {force}
[requirements.recovery]
signal = "e"
axes = ["Z"]
below = 2e-3
within_after_pulse = 0.05
[requirements.settled]
signal = "e"
settled_by = 0.15
'''


def always_margin(t, x, bound, start, end):
    inside = (t >= start - 1e-9) & (t <= end + 1e-9)
    return np.min(bound - np.abs(x[inside]))


def recovery_margin(t, x, bound, start, within):
    """max over t' in [start, start + within] of min over t >= t' of bound - |x|, per column,
    then the smallest over the columns: a loop over t', as the definition reads."""
    room = bound - np.abs(x)
    best = np.full(x.shape[1], -np.inf)
    for k in np.flatnonzero((t >= start - 1e-9) & (t <= start + within + 1e-9)):
        best = np.maximum(best, room[k:].min(axis=0))
    return best.min()


class RequirementsTest(TempDirTest):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        # First without requirements: the worst |e| over [0.1, 0.2] of trial 0's computed torque
        # sets the boundary case below exactly.
        cls.plain = cls.study_file("plain", "")
        done = run("study", cls.plain, "--out", cls.path("plain.h5"), "--quiet")
        assert done.returncode == 0, done.stderr
        with h5py.File(cls.path("plain.h5"), "r") as f:
            t = f["timeseries/t"][0]
            e = f["timeseries/computed_torque/e"][0][:, :3]
            f_tsmc = f["timeseries/tsmc_prototype/force"][:]
        inside = (t >= 0.1 - 1e-9) & (t <= 0.2 + 1e-9)
        cls.boundary = float(np.abs(e[inside]).max())
        cls.force_bound = float(np.nanmax(np.abs(f_tsmc))) * 0.9  # TSMC fails it somewhere
        text = REQUIREMENTS.format(tracking=repr(cls.boundary), force=repr(cls.force_bound))
        cls.with_req = cls.study_file("with", text)
        done = run("study", cls.with_req, "--out", cls.path("with.h5"), "--quiet")
        assert done.returncode == 0, done.stderr
        cls.printed = done.stdout

    @classmethod
    def study_file(cls, name, requirements):
        path = cls.path(name + ".toml")
        with open(path, "w") as stream:
            stream.write(STUDY + requirements)
        return path

    def test_margins_are_the_signals_stl_margins(self):
        with h5py.File(self.path("with.h5"), "r") as f:
            names = [str(n) for n in f["runs/tsmc_prototype/requirement_margin"].attrs["columns"]]
            self.assertEqual(names, ["tracking", "angles", "force", "recovery", "settled"])
            units = [str(u) for u in f["runs/tsmc_prototype/requirement_margin"].attrs["units"]]
            self.assertEqual(units, ["m", "rad", "N", "m", "m"])
            t_all = f["timeseries/t"][:]
            for c in f.attrs["controllers"]:
                margin = f[f"runs/{c}/requirement_margin"][:]
                passed = f[f"runs/{c}/requirement_pass"][:]
                self.assertTrue(np.array_equal(passed, (margin >= 0).astype(int)))
                for k in range(3):
                    t, e = t_all[k], f[f"timeseries/{c}/e"][k]
                    force = f[f"timeseries/{c}/force"][k]
                    expected = [
                        always_margin(t, e[:, :3], self.boundary, 0.1, 0.2),
                        always_margin(t, e[:, 3:], 1.0, 0.0, 0.2),
                        always_margin(t, force, self.force_bound, 0.0, 0.2),
                        recovery_margin(t, e[:, 2:3], 2e-3, 0.08, 0.05),
                        always_margin(t, e[:, :3], 1e-3, 0.15, 0.2),  # run.settling_band
                    ]
                    np.testing.assert_allclose(margin[k], expected, rtol=0, atol=1e-15,
                                               err_msg=f"{c}, trial {k}")
            # The three cases, as chosen: the boundary met at 0, a violation, a pass.
            ct = f["runs/computed_torque/requirement_margin"][:]
            self.assertEqual(ct[0, 0], 0.0)
            self.assertEqual(f["runs/computed_torque/requirement_pass"][0, 0], 1)
            tsmc = f["runs/tsmc_prototype/requirement_margin"][:]
            self.assertTrue((tsmc[:, 2] < 0).any())
            self.assertTrue((ct[:, 1] > 0).all())

    def test_the_references_example_is_the_study_files(self):
        with open(os.path.join(SOURCE, "docs", "reference", "study-file.md"),
                  encoding="utf-8") as stream:
            page = stream.read()
        block = page[page.index("```toml\n[requirements.final_error]") + len("```toml\n"):]
        block = block[:block.index("```")]
        with open(os.path.join(SOURCE, "studies", "robustness-requirements.toml"),
                  encoding="utf-8") as stream:
            self.assertIn(block, stream.read())

    def test_the_resolved_study_loads_again_with_the_same_margins(self):
        # The report's replay study is the file's resolved configuration, where a settled_by
        # bound left at its default is recorded as one value per axis.
        from worst_cases import write_replay_study
        r = sr.open(self.path("with.h5"))
        self.assertEqual(r.config["study"]["requirements"]["settled"]["below"], [1e-3] * 3)
        study = write_replay_study(r, self.tmp.name)
        done = run("study", study, "--out", self.path("again.h5"), "--quiet")
        self.assertEqual(done.returncode, 0, done.stderr)
        # By name: the resolved configuration lists the requirements in TOML's key order.
        with h5py.File(self.path("with.h5"), "r") as a, h5py.File(self.path("again.h5")) as b:
            for c in a.attrs["controllers"]:
                margins = []
                for f in (a, b):
                    d = f[f"runs/{c}/requirement_margin"]
                    names = [str(n) for n in d.attrs["columns"]]
                    margins.append({n: d[:, k] for k, n in enumerate(names)})
                self.assertEqual(sorted(margins[0]), sorted(margins[1]))
                for name, values in margins[0].items():
                    np.testing.assert_array_equal(values, margins[1][name], err_msg=name)

    def test_a_study_without_requirements_has_no_requirement_datasets(self):
        with h5py.File(self.path("plain.h5"), "r") as f:
            self.assertNotIn("requirement_margin", f["runs/tsmc_prototype"])
            self.assertNotIn("[study.requirements", f.attrs["config"])
        self.assertEqual(sr.open(self.path("plain.h5")).requirements, {})

    def test_the_reader_and_the_one_summary(self):
        r = sr.open(self.path("with.h5"))
        self.assertEqual(r.requirements, {"tracking": "m", "angles": "rad", "force": "N",
                                          "recovery": "m", "settled": "m"})
        runs = r.runs.query("metric == 'requirement_margin' and axis == 'force'")
        self.assertEqual(len(runs), 3 * len(r.controllers))
        info = run("info", self.path("with.h5"))
        self.assertEqual(info.returncode, 0, info.stderr)
        self.assertEqual(info.stdout, self.printed)
        lines = info.stdout.splitlines()
        head = next(i for i, line in enumerate(lines)
                    if line.startswith("controller ") and "requirement" in line)
        starts = [lines[head].index(name) for name in REQUIREMENT_HEADER]
        rows = [[line[a:b].strip() for a, b in zip(starts, starts[1:] + [len(line)])]
                for line in lines[head + 1:head + 1 + 5 * len(r.controllers)]]
        ours = requirement_rows(r, r.controllers, lambda c: c)
        self.assertEqual(rows, ours)
        # The computed torque's tracking: its worst margin, in m, and the trial that gave it.
        margins = r.metric("computed_torque", "requirement_margin")[:, 0]
        ct = next(row for row in ours if row[0] == "computed_torque" and row[1] == "tracking")
        self.assertEqual(ct[2], f"{int((margins >= 0).sum())}/3")
        self.assertEqual(ct[4:], [f"{margins.min():.3g}", "m",
                                  str(r.trial_ids[int(np.argmin(margins))])])

    def test_the_report_shows_the_requirements(self):
        out = self.path("with.report")
        done = subprocess.run([REPORT, self.path("with.h5"), "--out", out], capture_output=True,
                              text=True, timeout=600)
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(os.path.join(out, "index.html"), encoding="utf-8") as stream:
            page = stream.read()
        r = sr.open(self.path("with.h5"))
        for row in requirement_rows(r, r.controllers, label):
            self.assertIn("<tr><td>" + "</td><td>".join(html.escape(c) for c in row)
                          + "</td></tr>", page)

    def test_bad_specifications_are_exit_2_naming_the_key(self):
        base = '[requirements.r]\nsignal = "e"\n'
        cases = [
            ('[requirements.r]\nsignal = "q"\nbelow = 1.0\n', "requirements.r.signal",
             "unknown signal"),
            (base + "below = 1.0\nduring = [0.15, 0.1]\n", "requirements.r.during",
             "empty interval"),
            (base + "below = 1.0\nduring = [0.1, 0.1]\n", "requirements.r.during",
             "empty interval"),
            (base + "below = 1.0\nduring = [0.1, 0.5]\n", "requirements.r.during",
             "must lie in the run"),
            (base + "below = 1.0\nbound = 2.0\n", "requirements.r.bound", "unknown key"),
            (base + 'below = 1.0\naxes = ["X", "alpha"]\n', "requirements.r.axes", "mixes"),
            (base + 'below = 1.0\naxes = ["W"]\n', "requirements.r.axes", "unknown axis"),
            (base + "below = 0.0\n", "requirements.r.below", "positive"),
            (base + "below = 1.0\nsettled_by = 0.1\nduring = [0, 0.1]\n",
             "requirements.r.settled_by", "one form"),
            ('[requirements.r]\nsignal = "force"\nsettled_by = 0.1\n',
             "requirements.r.settled_by", "signal \"e\""),
        ]
        for k, (text, key, words) in enumerate(cases):
            with self.subTest(key=key, words=words):
                path = self.study_file(f"bad{k}", text)
                done = run("study", path, "--out", self.path(f"bad{k}.h5"), "--quiet")
                self.assertEqual(done.returncode, 2, done.stderr)
                self.assertIn(f"key '{key}'", done.stderr)
                self.assertIn(words, done.stderr)
                self.assertFalse(os.path.exists(self.path(f"bad{k}.h5")))

    def test_a_recovery_needs_a_pulse(self):
        path = self.path("nopulse.toml")
        with open(path, "w") as stream:
            stream.write(f'extends = "{PLATE_STUDY}"\nname = "p"\n[requirements.r]\n'
                         'signal = "e"\nbelow = 1.0\nwithin_after_pulse = 0.1\n')
        done = run("study", path, "--out", self.path("nopulse.h5"), "--quiet")
        self.assertEqual(done.returncode, 2, done.stderr)
        self.assertIn("key 'requirements.r.within_after_pulse'", done.stderr)
