"""Every drawn value reaches /trials/params with its unit and distribution, per leg and per axis,
and each sampling design gives the same file whatever the thread count; a Latin hypercube puts
one trial in each stratum.

Run by ctest with STEWARTLAB_CLI (the stewartlab executable) and STEWARTLAB_SOURCE_DIR set.
"""
import os
import subprocess
import tempfile
import unittest

import h5py
import numpy as np

CLI = os.environ["STEWARTLAB_CLI"]
SOURCE = os.environ["STEWARTLAB_SOURCE_DIR"]
STUDY = os.path.join(SOURCE, "tests", "data", "short-study-designs.toml")


def run_study(study, out, *extra):
    result = subprocess.run([CLI, "study", study, "--out", out, *extra],
                            capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    return out


def params(path):
    with h5py.File(path, "r") as f:
        return {n: (d[:], dict(d.attrs)) for n, d in f["trials/params"].items()}


class UncertaintyDesignsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def study_with(self, sampling):
        """The designs study with `sampling`, written beside the original (its paths resolve)."""
        text = open(STUDY).read().replace('sampling = "latin_hypercube"', f'sampling = "{sampling}"')
        path = os.path.join(SOURCE, "tests", "data", f".test-designs-{sampling}-{os.getpid()}.toml")
        with open(path, "w") as f:
            f.write(text)
        self.addCleanup(os.remove, path)
        return path

    def test_every_drawn_value_is_stored_with_unit_and_distribution(self):
        p = params(run_study(STUDY, os.path.join(self.tmp.name, "lhs.h5"), "--threads", "2"))
        names = ([f"friction_coeff_leg{i}" for i in range(1, 7)]
                 + ["payload_mass", "noise_std_scale", "leg_mass_scale", "viscous_friction",
                    "pulse_start"]
                 + [f"start_angle_error_{a}" for a in "xyz"]
                 + [f"rate_bias_linear_{a}" for a in "xyz"])
        self.assertEqual(sorted(p), sorted(names))
        values, attrs = p["friction_coeff_leg3"]
        self.assertEqual(attrs["units"], "N")
        self.assertEqual(attrs["distribution"], "uniform(low=800, high=1200)")
        self.assertEqual(p["viscous_friction"][1]["units"], "N s/m")
        self.assertEqual(p["start_angle_error_y"][1]["distribution"], "normal(mean=0, std=0.001)")
        np.testing.assert_array_equal(p["rate_bias_linear_z"][0], [1e-4] * 4)
        # Latin hypercube over 4 trials: each leg's friction has one trial in each 100 N band.
        for leg in range(1, 7):
            bands = np.floor((p[f"friction_coeff_leg{leg}"][0] - 800.0) / 100.0)
            self.assertEqual(sorted(bands), [0, 1, 2, 3], leg)
        self.assertTrue(np.all((p["pulse_start"][0] >= 0.05) & (p["pulse_start"][0] <= 0.2)))
        self.assertTrue(np.all((p["viscous_friction"][0] >= 10) & (p["viscous_friction"][0] <= 100)))
        # Independent legs: the six frictions of a trial differ.
        legs = np.array([p[f"friction_coeff_leg{i}"][0] for i in range(1, 7)])
        self.assertTrue(np.all(np.ptp(legs, axis=0) > 0))

    def test_each_design_gives_the_same_file_whatever_the_thread_count(self):
        for sampling in ("random", "latin_hypercube", "sobol"):
            study = self.study_with(sampling)
            one = run_study(study, os.path.join(self.tmp.name, f"{sampling}-1.h5"), "--threads", "1")
            two = run_study(study, os.path.join(self.tmp.name, f"{sampling}-2.h5"), "--threads", "2")
            p1, p2 = params(one), params(two)
            self.assertEqual(sorted(p1), sorted(p2))
            for name in p1:
                np.testing.assert_array_equal(p1[name][0], p2[name][0], f"{sampling} {name}")
            with h5py.File(one, "r") as a, h5py.File(two, "r") as b:
                np.testing.assert_array_equal(a["runs/tsmc_prototype/itse"][:],
                                              b["runs/tsmc_prototype/itse"][:], sampling)


if __name__ == "__main__":
    unittest.main()
