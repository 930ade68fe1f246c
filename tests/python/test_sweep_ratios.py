"""The paper's high-gain claim in shape, on a few trials of studies/paper-rn-gains.toml: the robust
nonlinear law's final-error ratio to the TSMC prototype falls as Lambda~ grows, and K~ stops
mattering to it once Lambda~ is large (docs/validation/paper-rn-gains.md has the full table).
Also stewartlab.sweep_ratios' paired ratios against values computed here from the raw metrics,
and the ratio figure."""
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

CLI = os.environ["STEWARTLAB_CLI"]
SOURCE = os.environ["STEWARTLAB_SOURCE_DIR"]
sys.path.insert(0, os.path.join(SOURCE, "python"))
import stewartlab.results as sr  # noqa: E402
import stewartlab.sweep_ratios as swr  # noqa: E402

STUDY = os.path.join(SOURCE, "studies", "paper-rn-gains.toml")
TRIALS = 3


class PaperRnGainsTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.path = os.path.join(cls.tmp.name, "gains.h5")
        # The shape needs no cross-check (its own test covers it), and a few trials suffice.
        done = subprocess.run([CLI, "study", STUDY, "--out", cls.path, "--trials", str(TRIALS),
                               "--set", "plant.crosscheck_every=0", "--quiet"],
                              capture_output=True, text=True, timeout=600)
        assert done.returncode == 0, done.stderr
        cls.results = sr.open(cls.path)
        cls.table = swr.variant_ratios(cls.results, "robust_nonlinear", "tsmc_prototype")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def ratio(self, lam, k_gain, metric="final_error"):
        row = self.table[(self.table["lambda"] == lam) & (self.table["k_gain"] == k_gain)]
        self.assertEqual(len(row), 1)
        return float(row[f"{metric}_median"].iloc[0])

    def test_the_grid_is_the_issue_s(self):
        self.assertEqual(sorted(set(self.table["lambda"])), [1, 3, 10, 20, 30, 50])
        self.assertEqual(sorted(set(self.table["k_gain"])), [1e4, 3e4, 1e5])
        self.assertTrue((self.table["pairs"] == TRIALS).all(), self.table["pairs"])

    def test_final_error_ratio_falls_with_lambda_for_every_k_gain(self):
        for k_gain in (1e4, 3e4, 1e5):
            ratios = [self.ratio(lam, k_gain) for lam in (1, 3, 10, 20, 30, 50)]
            self.assertTrue(np.all(np.diff(ratios) < 0), (k_gain, ratios))
            self.assertGreater(ratios[0], 5.0)   # far from TSMC's precision at Lambda~ = 1
            self.assertLess(ratios[-1], 1.2)     # about TSMC's at Lambda~ = 50

    def test_k_gain_matters_at_small_lambda_and_not_at_large(self):
        def spread(lam):
            r = [self.ratio(lam, k) for k in (1e4, 3e4, 1e5)]
            return max(r) / min(r)
        self.assertGreater(spread(1), 1.5)
        for lam in (10, 20, 30, 50):
            self.assertLess(spread(lam), 1.05, lam)

    def test_ratios_are_the_paired_medians_of_the_raw_metrics(self):
        name = "robust_nonlinear[lambda=10,k_gain=30000]"
        law = self.results.metric(name, "max_abs_error_final")[:, :3].max(axis=1)
        ref = self.results.metric("tsmc_prototype", "max_abs_error_final")[:, :3].max(axis=1)
        self.assertAlmostEqual(self.ratio(10, 3e4), float(np.median(law / ref)), places=12)
        peak = (self.results.metric(name, "peak_force").max(axis=1)
                / self.results.metric("tsmc_prototype", "peak_force").max(axis=1))
        self.assertAlmostEqual(self.ratio(10, 3e4, "peak_force"), float(np.median(peak)),
                               places=12)

    def test_markdown_table_and_command(self):
        done = subprocess.run([sys.executable, "-m", "stewartlab.sweep_ratios", self.path,
                               "--base", "robust_nonlinear", "--reference", "tsmc_prototype"],
                              capture_output=True, text=True, timeout=120,
                              env={**os.environ, "PYTHONPATH": os.path.join(SOURCE, "python")})
        self.assertEqual(done.returncode, 0, done.stderr)
        rows = [line for line in done.stdout.splitlines() if line.startswith("| ")]
        self.assertEqual(len(rows), 1 + 18)  # header and one row per variant
        self.assertIn("smallest lambda whose final-error ratio interval reaches 1", done.stdout)

    def test_unknown_base_or_reference_is_exit_2(self):
        for args in (["--base", "ctsmc", "--reference", "tsmc_prototype"],
                     ["--base", "robust_nonlinear", "--reference", "nobody"]):
            done = subprocess.run([sys.executable, "-m", "stewartlab.sweep_ratios", self.path,
                                   *args], capture_output=True, text=True, timeout=120,
                                  env={**os.environ, "PYTHONPATH": os.path.join(SOURCE, "python")})
            self.assertEqual(done.returncode, 2, done.stderr)
            self.assertIn(args[1] if args[1] == "ctsmc" else "nobody", done.stderr)

    def test_ratio_figure_is_drawn_without_clipped_text(self):
        import matplotlib
        matplotlib.use("Agg")
        import stewartlab.figures as sf
        fig = sf.ratios(self.results, "robust_nonlinear", "tsmc_prototype")
        self.assertEqual(sf.problems(fig), [])
        # One line per K~ on each of the two panels, and the reference's line at 1.
        self.assertEqual([len(ax.get_lines()) for ax in fig.axes], [3 + 1, 3 + 1])
        path, = sf.save(fig, os.path.join(self.tmp.name, "ratios"), ("png",))
        self.assertGreater(os.path.getsize(path), 10000)

if __name__ == "__main__":
    unittest.main()
