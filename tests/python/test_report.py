"""stewartlab-report on a results file: the page and its figures are written and name what they
show; bad input is a clear error with exit code 2. Files: a short study, a many-trial study, a
one-trial simulate, a sweep (hand-written variants made a sweep by the attributes a sweep
writes) and incomplete ones."""
import html
import os
import re
import shlex
import subprocess
import sys
import tempfile
import unittest

import h5py
import matplotlib.image
import numpy as np

from results_support import reseal

CLI = os.environ["STEWARTLAB_CLI"]
SOURCE = os.environ["STEWARTLAB_SOURCE_DIR"]
REPORT = os.path.join(SOURCE, "apps", "report", "stewartlab-report")
STUDY = os.path.join(SOURCE, "tests", "data", "short-study.toml")
# Twelve trials on the plate plant (a second): enough for the statistics and the PRCC.
MANY = os.path.join(SOURCE, "tests", "data", "plate-study.toml")
SWEEP = os.path.join(SOURCE, "tests", "data", "sweep-study.toml")


def assert_not_blank(case, path, colours=20):
    """A PNG (or a GIF frame) with lines in several colours, not an empty canvas."""
    pixels = matplotlib.image.imread(path)
    found = np.unique(pixels.reshape(-1, pixels.shape[-1]), axis=0)
    case.assertGreater(len(found), colours, f"{path} looks blank")


def page(out):
    with open(os.path.join(out, "index.html"), encoding="utf-8") as stream:
        return stream.read()


class StudyCase(unittest.TestCase):
    """Runs STUDY once into a temporary folder (cls.results); `report` runs the report, and
    `default_report` the report without options, once for all the class's tests."""
    STUDY = STUDY
    NAME = "short.h5"
    _default_report = None

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.results = os.path.join(cls.tmp.name, cls.NAME)
        done = subprocess.run([CLI, "study", cls.STUDY, "--out", cls.results],
                              capture_output=True, text=True, timeout=600)
        assert done.returncode == 0, done.stderr

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def report(self, *args):
        return subprocess.run([REPORT, *args], capture_output=True, text=True, timeout=600)

    def default_report(self):
        """The folder of `stewartlab-report cls.results` (made by the first test that asks)."""
        cls = type(self)
        if cls._default_report is None:
            out = os.path.join(cls.tmp.name, "default-report")
            done = subprocess.run([REPORT, cls.results, "--out", out], capture_output=True,
                                  text=True, timeout=600)
            cls._default_report = (done, out)
        done, out = cls._default_report
        self.assertEqual(done.returncode, 0, done.stderr)
        return out


class ReportTest(StudyCase):

    def test_page_and_figures(self):
        out = self.default_report()
        for name in ("errors.png", "forces.png", "itse.png", "robustness.png"):
            path = os.path.join(out, name)
            self.assertGreater(os.path.getsize(path), 10000, name)
            with open(path, "rb") as stream:
                self.assertEqual(stream.read(8), b"\x89PNG\r\n\x1a\n", name)
        with open(os.path.join(out, "index.html"), encoding="utf-8") as stream:
            page = stream.read()
        for text in ("short", "errors.png", "forces.png", "ITSE X (m² s)", "TSMC prototype",
                     "computed_torque", "<td>4/4</td>"):
            self.assertIn(text, page)
        self.assertNotIn("Incomplete", page)
        # Not a search's file (no [search] table): no search section (python.search_report).
        self.assertNotIn("Worst-case search", page)
        self.assertFalse(os.path.exists(os.path.join(out, "search-convergence.png")))

    def test_paper_laws_and_baselines_have_figures_of_their_own(self):
        out = self.default_report()
        for name in ("errors.png", "forces.png", "errors-baselines.png", "forces-baselines.png"):
            assert_not_blank(self, os.path.join(out, name), colours=50)
        only = os.path.join(self.tmp.name, "only")
        done = self.report(self.results, "--out", only, "--controllers", "computed_torque")
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertFalse(os.path.exists(os.path.join(only, "errors-baselines.png")))
        with open(os.path.join(only, "index.html"), encoding="utf-8") as stream:
            page = stream.read()
        self.assertIn("computed_torque", page)
        self.assertNotIn("TSMC prototype", page)
        unknown = self.report(self.results, "--out", only, "--controllers", "magic")
        self.assertEqual(unknown.returncode, 2)
        self.assertIn("no controller magic in the file (it has: tsmc_prototype, computed_torque)",
                      unknown.stderr)

    def test_incomplete_file_is_flagged(self):
        partial = os.path.join(self.tmp.name, "partial.h5")
        with open(self.results, "rb") as src, open(partial, "wb") as dst:
            dst.write(src.read())
        with h5py.File(partial, "r+") as f:
            f.attrs["trials_planned"] = 5
            reseal(f)
        out = os.path.join(self.tmp.name, "partial-report")
        self.assertEqual(self.report(partial, "--out", out).returncode, 0)
        with open(os.path.join(out, "index.html"), encoding="utf-8") as stream:
            self.assertIn("Incomplete: 4 of 5", stream.read())

    def test_bad_input(self):
        missing = self.report(os.path.join(self.tmp.name, "none.h5"), "--out", self.tmp.name)
        self.assertEqual(missing.returncode, 2)
        self.assertIn("no such file", missing.stderr)
        text = os.path.join(self.tmp.name, "text.h5")
        with open(text, "w") as stream:
            stream.write("not hdf5")
        bad = self.report(text, "--out", self.tmp.name)
        self.assertEqual(bad.returncode, 2)
        self.assertIn("not a readable HDF5 file", bad.stderr)
        trial = self.report(self.results, "--out", self.tmp.name, "--trial", "3")
        self.assertEqual(trial.returncode, 2)
        self.assertIn("no signals of trial 3", trial.stderr)


class ManyTrialsReportTest(StudyCase):
    """The statistics of a many-trial file: tables, tornado plot and ECDFs, and --reference."""
    STUDY = MANY
    NAME = "plate.h5"

    def report(self, *args):
        return super().report(self.results, *args)

    def test_statistics_tables_and_figures(self):
        out = self.default_report()
        for name in ("sensitivity.png", "itse-ecdf.png"):
            assert_not_blank(self, os.path.join(out, name))
        with open(os.path.join(out, "index.html"), encoding="utf-8") as stream:
            page = stream.read()
        for text in ("failure rate [Wilson 95 %]", "IQR", "95th pct",
                     "Paired against TSMC prototype", "median ratio [bootstrap 95 %]",
                     "Wilcoxon p", "Spearman ρ", "PRCC", "friction_coeff (N)",
                     "noise_std_scale (1)", "sensitivity.png", "itse-ecdf.png"):
            self.assertIn(text, page)
        # Every law is compared with the reference, never the reference with itself.
        self.assertNotIn("<td>TSMC prototype</td><td>X</td>", page)
        self.assertIn("<td>computed_torque</td><td>X</td><td>12</td>", page)

    def test_reference_option(self):
        out = os.path.join(self.tmp.name, "by-ct")
        done = self.report("--out", out, "--reference", "computed_torque")
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(os.path.join(out, "index.html"), encoding="utf-8") as stream:
            page = stream.read()
        self.assertIn("Paired against computed_torque", page)
        self.assertIn("<td>TSMC prototype</td><td>X</td><td>12</td>", page)

    def test_unknown_reference(self):
        done = self.report("--out", os.path.join(self.tmp.name, "bad"), "--reference", "pid")
        self.assertEqual(done.returncode, 2)
        self.assertIn("--reference pid: not a controller", done.stderr)
        self.assertIn("tsmc_prototype, computed_torque", done.stderr)


    def test_worst_cases_replay_exactly(self):
        out = self.default_report()
        text = page(out)
        self.assertIn("Worst trials per controller (at most 5)", text)
        commands = re.findall(r"stewartlab simulate --study \S+ --controller computed_torque "
                              r"--trial (\d+) --out replay-\d+.h5", text)
        self.assertEqual(len(commands), 5)
        # The worst computed_torque trial first: the largest ITSE summed over axes.
        sys.path.insert(0, os.path.join(SOURCE, "python"))
        import stewartlab.results as sr
        r = sr.open(self.results)
        itse = r.metric("computed_torque", "itse").sum(axis=1)
        self.assertEqual(int(commands[0]), int(r.trial_ids[np.argmax(itse)]))
        # The command, run as printed (from the report's study.toml), gives the same numbers.
        worst = int(commands[0])
        replay = os.path.join(self.tmp.name, "replay.h5")
        done = subprocess.run([CLI, "simulate", "--study", os.path.join(out, "study.toml"),
                               "--controller", "computed_torque", "--trial", str(worst),
                               "--out", replay], capture_output=True, text=True, timeout=600)
        self.assertEqual(done.returncode, 0, done.stderr)
        again = sr.open(replay)
        np.testing.assert_allclose(again.metric("computed_torque", "itse")[0],
                                   r.metric("computed_torque", "itse")[list(r.trial_ids)
                                                                      .index(worst)],
                                   rtol=1e-12)


class OneTrialReportTest(unittest.TestCase):
    """A file of one trial (simulate): signals and tables, no statistics over trials."""

    def test_one_trial(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "one.h5")
            done = subprocess.run([CLI, "simulate", "--study", MANY, "--controller",
                                   "tsmc_prototype", "--trial", "3", "--out", path],
                                  capture_output=True, text=True, timeout=600)
            self.assertEqual(done.returncode, 0, done.stderr)
            out = os.path.join(tmp, "report")
            done = subprocess.run([REPORT, path, "--out", out], capture_output=True, text=True,
                                  timeout=600)
            self.assertEqual(done.returncode, 0, done.stderr)
            for name in ("errors.png", "forces.png", "itse.png"):
                assert_not_blank(self, os.path.join(out, name))
            self.assertFalse(os.path.exists(os.path.join(out, "robustness.png")))
            text = page(out)
            self.assertIn("Summary over 1 trial(s)", text)
            self.assertIn("--trial 3 --out replay-3.h5", text)


def make_sweep(path):
    """Names the sweep study's variants k1_<K>_beta_0p<B> as a sweep names them,
    tsmc_prototype[k1=<K>,beta=0.<B>], and gives their groups the sweep's attributes."""
    with h5py.File(path, "r+") as f:
        names = []
        for c in [str(c) for c in f.attrs["controllers"]]:
            m = re.fullmatch(r"k1_([0-9e]+)_beta_0p([0-9])", c)
            if not m:
                names.append(c)
                continue
            k1, beta = float(m.group(1)), float("0." + m.group(2))
            new = f"tsmc_prototype[k1={m.group(1)},beta={beta}]"
            for group in ("runs", "timeseries"):
                f.move(f"{group}/{c}", f"{group}/{new}")
            g = f["runs"][new]
            g.attrs["base_controller"] = "tsmc_prototype"
            g.attrs["sweep_keys"] = np.array(["k1", "beta"], dtype=h5py.string_dtype())
            g.attrs["sweep_values"] = np.array([k1, beta])
            reseal(g)
            names.append(new)
        f.attrs["controllers"] = np.array(names, dtype=h5py.string_dtype())
        reseal(f)


class SweepReportTest(StudyCase):
    """A sweep file: each metric against each swept value, Pareto fronts, failed variants."""
    STUDY = SWEEP
    NAME = "sweep.h5"

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        make_sweep(cls.results)

    def test_sweep_figures_and_table(self):
        sys.path.insert(0, os.path.join(SOURCE, "python"))
        import stewartlab.results as sr
        sweeps = sr.open(self.results).sweeps
        self.assertEqual(len(sweeps), 7 * 2)
        self.assertEqual(set(sweeps.base_controller), {"tsmc_prototype"})
        out = os.path.join(self.tmp.name, "report")
        done = self.report(self.results, "--out", out)
        self.assertEqual(done.returncode, 0, done.stderr)
        for name in ("sweep-tsmc_prototype.png", "pareto.png"):
            assert_not_blank(self, os.path.join(out, name))
        text = page(out)
        self.assertIn("Sweep: medians of ok runs per controller", text)
        self.assertIn("k1=1e+12, beta=0.7", text)
        # The diverging variant: failure rate 1, and its runs head the worst cases.
        self.assertIn("<td>1 [0.61, 1]</td>", text)
        self.assertIn("stroke_limit", text)
        self.assertIn("--controller 'tsmc_prototype[k1=1e12,beta=0.7]' --trial 0",
                      html.unescape(text))
        # --controllers splits at the commas between names, not inside a variant's brackets.
        two = os.path.join(self.tmp.name, "two")
        done = self.report(self.results, "--out", two, "--controllers",
                           "tsmc_prototype[k1=2000,beta=0.5],computed_torque")
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertNotIn("k1=5000", page(two))


class ReplayStudyTest(unittest.TestCase):
    """The worst cases' replay commands, run as printed, give the study row's numbers: for the
    paper study (whose resolved controllers carry the loader's warnings) and for sweep variants
    (whose resolved tables carry the sweep's attributes, and whose plant values are the
    variant's). Both used to fail with "unknown key"."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)

    def path(self, name):
        return os.path.join(self.tmp.name, name)

    def assert_replays(self, results, *controllers):
        """Runs the report on `results`, then its first replay command of each controller."""
        sys.path.insert(0, os.path.join(SOURCE, "python"))
        import stewartlab.results as sr
        out = self.path("report")
        done = subprocess.run([REPORT, results, "--out", out], capture_output=True, text=True,
                              timeout=600)
        self.assertEqual(done.returncode, 0, done.stderr)
        commands = [shlex.split(c) for c in re.findall(r"stewartlab simulate [^<]*?replay-\d+\.h5",
                                                       html.unescape(page(out)))]
        study = sr.open(results)
        for controller in controllers:
            mine = [c for c in commands if c[c.index("--controller") + 1] == controller]
            self.assertTrue(mine, f"no replay command of {controller} in {commands}")
            command = mine[0]
            trial = int(command[command.index("--trial") + 1])
            replayed = subprocess.run([CLI, *command[1:], "--overwrite"], capture_output=True,
                                      text=True, timeout=600, cwd=self.tmp.name)
            self.assertEqual(replayed.returncode, 0, f"{command}: {replayed.stderr}")
            replay = sr.open(os.path.join(self.tmp.name, command[-1]))
            self.assertEqual(list(replay.trial_ids), [trial])
            row = list(study.trial_ids).index(trial)
            for metric in ("itse", "iae", "rms_force", "peak_force", "chattering"):
                np.testing.assert_array_equal(replay.metric(controller, metric)[0],
                                              study.metric(controller, metric)[row],
                                              f"{controller} {metric}")

    def test_the_paper_studys_replay_gives_its_numbers(self):
        results = self.path("paper.h5")
        done = subprocess.run([CLI, "study", os.path.join(SOURCE, "studies", "paper.toml"),
                               "--out", results, "--set", "run.duration=0.05",
                               "--controllers", "tsmc_prototype", "--quiet"],
                              capture_output=True, text=True, timeout=600)
        self.assertEqual(done.returncode, 0, done.stderr)
        with h5py.File(results, "r") as f:  # the case that failed: the loader's warnings
            self.assertIn("warnings", f.attrs["config"])
        self.assert_replays(results, "tsmc_prototype")

    def test_a_sweep_variants_replay_gives_its_numbers(self):
        study = self.path("sweep.toml")
        with open(study, "w") as stream:
            stream.write(f'extends = "{MANY}"\ntrials = 2\ntimeseries = 1\n[sweep]\n'
                         '"controllers.tsmc_prototype.k1" = [1000, 5000]\n'
                         '"plant.friction_smoothing_velocity" = [0.01, 0.02]\n')
        results = self.path("sweep.h5")
        done = subprocess.run([CLI, "study", study, "--out", results, "--quiet"],
                              capture_output=True, text=True, timeout=600)
        self.assertEqual(done.returncode, 0, done.stderr)
        # A variant of both keys, and one of the plant key alone.
        self.assert_replays(results,
                            "tsmc_prototype[k1=5000,plant.friction_smoothing_velocity=0.02]",
                            "computed_torque[plant.friction_smoothing_velocity=0.02]")


class AnimationTest(StudyCase):
    def test_animation_from_the_file(self):
        out = os.path.join(self.tmp.name, "animated")
        done = self.report(self.results, "--out", out, "--animate", "1")
        self.assertEqual(done.returncode, 0, done.stderr)
        movies = [n for n in os.listdir(out) if n.startswith("animation-trial1.")]
        self.assertEqual(len(movies), 1, os.listdir(out))
        movie = os.path.join(out, movies[0])
        with open(movie, "rb") as stream:
            head = stream.read(12)
        if movie.endswith(".gif"):
            self.assertEqual(head[:6], b"GIF89a")
            from PIL import Image
            with Image.open(movie) as gif:
                self.assertGreaterEqual(gif.n_frames, 40)
                gif.seek(gif.n_frames // 2)
                frame = os.path.join(self.tmp.name, "frame.png")
                gif.convert("RGB").save(frame)
            assert_not_blank(self, frame)
        else:
            self.assertEqual(head[4:8], b"ftyp")
        self.assertIn(movies[0], page(out))
        bad = self.report(self.results, "--out", out, "--animate", "3")
        self.assertEqual(bad.returncode, 2)
        self.assertIn("--animate 3: no signals of trial 3", bad.stderr)


if __name__ == "__main__":
    unittest.main()
