"""stewartlab-report on a results file: the page and its figures are written and name what they
show; bad input is a clear error with exit code 2."""
import os
import subprocess
import tempfile
import unittest

import h5py
import matplotlib.image
import numpy as np

CLI = os.environ["STEWARTLAB_CLI"]
SOURCE = os.environ["STEWARTLAB_SOURCE_DIR"]
REPORT = os.path.join(SOURCE, "apps", "report", "stewartlab-report")
STUDY = os.path.join(SOURCE, "tests", "data", "short-study.toml")
# Twelve trials on the plate plant (a second): enough for the statistics and the PRCC.
MANY = os.path.join(SOURCE, "tests", "data", "plate-study.toml")


class ReportTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.results = os.path.join(cls.tmp.name, "short.h5")
        done = subprocess.run([CLI, "study", STUDY, "--out", cls.results],
                              capture_output=True, text=True, timeout=600)
        assert done.returncode == 0, done.stderr

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def report(self, *args):
        return subprocess.run([REPORT, *args], capture_output=True, text=True, timeout=600)

    def test_page_and_figures(self):
        out = os.path.join(self.tmp.name, "report")
        done = self.report(self.results, "--out", out)
        self.assertEqual(done.returncode, 0, done.stderr)
        for name in ("errors.png", "forces.png", "itse.png", "robustness.png"):
            path = os.path.join(out, name)
            self.assertGreater(os.path.getsize(path), 10000, name)
            with open(path, "rb") as stream:
                self.assertEqual(stream.read(8), b"\x89PNG\r\n\x1a\n", name)
        with open(os.path.join(out, "index.html"), encoding="utf-8") as stream:
            page = stream.read()
        for text in ("short", "errors.png", "forces.png", "ITSE X (m² s)", "TSMC prototype",
                     "computed_torque", "ok: 4"):
            self.assertIn(text, page)
        self.assertNotIn("Incomplete", page)

    def test_paper_laws_and_baselines_have_figures_of_their_own(self):
        import matplotlib.image
        import numpy as np
        out = os.path.join(self.tmp.name, "split")
        self.assertEqual(self.report(self.results, "--out", out).returncode, 0)
        for name in ("errors.png", "forces.png", "errors-baselines.png", "forces-baselines.png"):
            pixels = matplotlib.image.imread(os.path.join(out, name))
            # Not a blank canvas: lines in several colours.
            self.assertGreater(len(np.unique(pixels.reshape(-1, pixels.shape[-1]), axis=0)), 50,
                               name)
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


class ManyTrialsReportTest(unittest.TestCase):
    """The statistics of a many-trial file: tables, tornado plot and ECDFs, and --reference."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.results = os.path.join(cls.tmp.name, "plate.h5")
        done = subprocess.run([CLI, "study", MANY, "--out", cls.results],
                              capture_output=True, text=True, timeout=600)
        assert done.returncode == 0, done.stderr

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def report(self, *args):
        return subprocess.run([REPORT, self.results, *args], capture_output=True, text=True,
                              timeout=600)

    def test_statistics_tables_and_figures(self):
        out = os.path.join(self.tmp.name, "report")
        done = self.report("--out", out)
        self.assertEqual(done.returncode, 0, done.stderr)
        for name in ("sensitivity.png", "itse-ecdf.png"):
            pixels = matplotlib.image.imread(os.path.join(out, name))
            colours = np.unique(pixels.reshape(-1, pixels.shape[-1]), axis=0)
            self.assertGreater(len(colours), 20, f"{name} looks blank")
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


if __name__ == "__main__":
    unittest.main()
