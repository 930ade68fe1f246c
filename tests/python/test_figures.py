"""stewartlab.figures: the paper's Fig. 2 and Fig. 3 as one-column PDFs a journal takes (3.5 in
wide, TrueType fonts embedded, no Type 3), and every figure of a study with 12 controllers and
a 3 x 3 sweep free of clipped or overlapping text (stewartlab.figures.problems), with a distinct
look for every controller."""
import os
import re
import subprocess
import sys
import tempfile
import unittest

import matplotlib

matplotlib.use("Agg")

CLI = os.environ["STEWARTLAB_CLI"]
SOURCE = os.environ["STEWARTLAB_SOURCE_DIR"]
sys.path.insert(0, os.path.join(SOURCE, "python"))
import stewartlab.figures as sf  # noqa: E402
import stewartlab.results as sr  # noqa: E402

STUDY = os.path.join(SOURCE, "tests", "data", "many-laws-sweep.toml")


class FiguresTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        path = os.path.join(cls.tmp.name, "many.h5")
        done = subprocess.run([CLI, "study", STUDY, "--out", path, "--quiet"],
                              capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, done.stderr
        cls.results = sr.open(path)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_twelve_controllers_in_a_three_by_three_sweep(self):
        self.assertEqual(len(self.results.controllers), 12)
        self.assertEqual(len(set(self.results.sweeps["controller"])), 9)

    def test_every_controller_has_its_own_look_and_a_readable_name(self):
        looks = sf.looks(self.results.controllers)
        pairs = {(look["color"], look["linestyle"]) for look in looks.values()}
        self.assertEqual(len(pairs), 12)
        self.assertEqual(sf.label_of("tsmc_prototype[k1=5000,beta=0.6]"),
                         "TSMC prototype, k1 = 5000, beta = 0.6")
        self.assertEqual(sf.label_of("ctsmc", {"ctsmc": "CTSMC [15]"}), "CTSMC [15]")
        # The paper's laws keep their colour in a sweep.
        self.assertEqual(looks["tsmc_prototype[k1=2000,beta=0.5]"]["color"],
                         sf.looks(["tsmc_prototype"])["tsmc_prototype"]["color"])

    def test_no_figure_has_clipped_or_overlapping_text(self):
        r = self.results
        figures = {
            "errors": lambda: sf.errors(r, title="Tracking errors e = q - q_d, every law, "
                                                  "trial 0 (grey: force pulse)"),
            "forces": lambda: sf.forces(r, title="Actuator forces, every law, trial 0: moving "
                                                 "average bold, raw trace faint"),
            "itse_bars": lambda: sf.itse_bars(r), "robustness": lambda: sf.robustness(r),
            "itse_ecdf": lambda: sf.itse_ecdf(r), "sensitivity": lambda: sf.sensitivity(r),
            "sweep": lambda: sf.sweep(r, "tsmc_prototype"), "pareto": lambda: sf.pareto(r),
            "ratios": lambda: sf.ratios(r, "tsmc_prototype", "robust_nonlinear"),
        }
        for style in (sf.report_style, sf.paper_style):
            with style():
                for name, make in figures.items():
                    fig = make()
                    self.assertEqual(sf.problems(fig), [], f"{name} in {style.__name__}")
                    sf.save(fig, os.path.join(self.tmp.name, f"{name}-{style.__name__}"),
                            ("png",))

    def test_the_checker_finds_an_overlap_and_a_clipped_title(self):
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(2, 2))
        ax.set_title("a title far too long to fit into a figure two inches wide, surely")
        ax.set_xticks([0, 0.001])
        ax.set_xticklabels(["a long tick label", "another long one"])
        found = sf.problems(fig)
        plt.close(fig)
        self.assertTrue(any("lies outside the figure" in p for p in found), found)
        self.assertTrue(any("overlaps" in p for p in found), found)

    def test_fig2_and_fig3_as_one_column_pdfs_with_embedded_truetype_fonts(self):
        stem = os.path.join(self.tmp.name, "fig")
        paper = ["tsmc_prototype[k1=5000,beta=0.6]", "robust_nonlinear", "ctsmc"]
        with sf.paper_style():
            for name, fig in (("2", sf.errors(self.results, controllers=paper,
                                              width=sf.ONE_COLUMN)),
                              ("3", sf.forces(self.results, controllers=paper,
                                              width=sf.ONE_COLUMN))):
                self.assertEqual(sf.problems(fig), [], f"Fig. {name}")
                pdf, = sf.save(fig, stem + name, ("pdf",))
                with open(pdf, "rb") as stream:
                    data = stream.read()
                box = re.search(rb"/MediaBox \[\s*0 0 ([\d.]+) ([\d.]+)\s*\]", data)
                self.assertAlmostEqual(float(box.group(1)), 3.5 * 72, places=0)
                self.assertIn(b"/FontFile2", data)        # TrueType programs embedded
                self.assertNotIn(b"/Type3", data)         # no bitmap-ish Type 3 fonts

    def test_unknown_format_is_refused(self):
        import matplotlib.pyplot as plt
        with self.assertRaisesRegex(ValueError, "allowed are pdf, svg, png"):
            sf.save(plt.figure(), os.path.join(self.tmp.name, "x"), ("jpeg",))


if __name__ == "__main__":
    unittest.main()
