"""stewartlab-report on a results file: the page and its figures are written and name what they
show; bad input is a clear error with exit code 2."""
import os
import subprocess
import tempfile
import unittest

import h5py

CLI = os.environ["STEWARTLAB_CLI"]
SOURCE = os.environ["STEWARTLAB_SOURCE_DIR"]
REPORT = os.path.join(SOURCE, "apps", "report", "stewartlab-report")
STUDY = os.path.join(SOURCE, "tests", "data", "short-study.toml")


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


if __name__ == "__main__":
    unittest.main()
