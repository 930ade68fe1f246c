"""The HDF5 results file, read with h5py as other tools will: the layout of docs/reference/results-format.md, the same
numbers whatever the thread count, a stopped study holding whole trials only and resuming to the
same numbers as an uninterrupted one, and refusing to replace a file without --overwrite.

Run by ctest with STEWARTLAB_CLI (the stewartlab executable) and STEWARTLAB_SOURCE_DIR set.
"""
import os
import re
import signal
import subprocess
import tempfile
import unittest

import h5py
import numpy as np

CLI = os.environ["STEWARTLAB_CLI"]
SOURCE = os.environ["STEWARTLAB_SOURCE_DIR"]
STUDY = os.path.join(SOURCE, "tests", "data", "short-study.toml")
CONTROLLERS = ["tsmc_prototype", "computed_torque"]


def run_study(out, *extra):
    return subprocess.run([CLI, "study", STUDY, "--out", out, *extra],
                          capture_output=True, text=True, timeout=600)


class ResultsFileTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.two_threads = os.path.join(cls.tmp.name, "two.h5")
        result = run_study(cls.two_threads, "--threads", "2")
        assert result.returncode == 0, result.stderr

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_root_attributes(self):
        with h5py.File(self.two_threads, "r") as f:
            self.assertEqual(f.attrs["format"], "stewartlab-results")
            self.assertEqual(int(f.attrs["format_version"]), 2)
            self.assertEqual(f.attrs["study"], "short")
            self.assertEqual(int(f.attrs["seed"]), 7)
            self.assertEqual(int(f.attrs["trials_planned"]), 4)
            # The study file's order, not the alphabet's.
            self.assertEqual(list(f.attrs["controllers"]), ["tsmc_prototype", "computed_torque"])
            for key in ("stewartlab_version", "git_revision", "created_utc"):
                self.assertTrue(f.attrs[key])
            self.assertIn("[study", f.attrs["config"])
            self.assertIn("friction_coeff = [ 800", f.attrs["config"].replace(".0", ""))

    def test_trials_and_runs_are_aligned_with_units(self):
        with h5py.File(self.two_threads, "r") as f:
            np.testing.assert_array_equal(f["trials/id"][:], [0, 1, 2, 3])
            self.assertEqual(f["trials/seed"].dtype, np.uint64)
            params = f["trials/params"]
            for name in ("friction_coeff", "payload_mass", "noise_std_scale", "leg_mass_scale"):
                values = params[name][:]
                self.assertEqual(values.shape, (4,))
                self.assertTrue(params[name].attrs["units"])
            self.assertEqual(params["friction_coeff"].attrs["distribution"],
                             "uniform(low=800, high=1200)")
            self.assertTrue(np.all((params["friction_coeff"][:] >= 800)
                                   & (params["friction_coeff"][:] <= 1200)))
            self.assertEqual(len(set(params["payload_mass"][:])), 4)
            for c in CONTROLLERS:
                g = f["runs"][c]
                self.assertEqual(h5py.check_enum_dtype(g["status"].dtype),
                                 {"ok": 0, "diverged": 1, "singular": 2, "stroke_limit": 3,
                                  "error": 4})
                np.testing.assert_array_equal(g["status"][:], 0)
                np.testing.assert_array_equal(g["trial_id"][:], [0, 1, 2, 3])
                self.assertEqual(g.attrs["law"], c)
                for name in ("itse", "iae", "rms_error", "max_abs_error_final", "settling_time"):
                    self.assertEqual(g[name].shape, (4, 6), name)
                    self.assertEqual(list(g[name].attrs["columns"]),
                                     ["X", "Y", "Z", "alpha", "beta", "gamma"])
                self.assertEqual(list(g["itse"].attrs["units"]), ["m^2 s"] * 3 + ["rad^2 s"] * 3)
                for name in ("rms_force", "peak_force"):
                    self.assertEqual(g[name].shape, (4, 6))
                    self.assertEqual(list(g[name].attrs["columns"]),
                                     ["leg1", "leg2", "leg3", "leg4", "leg5", "leg6"])
                    self.assertEqual(list(g[name].attrs["units"]), ["N"] * 6)
                self.assertEqual(g["wall_time"].shape, (4,))
                self.assertEqual(g["wall_time"].attrs["units"], "s")
                for name, ds in g.items():
                    self.assertGreater(len(ds.attrs["units"]), 0, name)
                    self.assertTrue(ds.attrs["description"], name)
                    self.assertIsNone(ds.maxshape[0], name + " is extendible")
                    self.assertIsNotNone(ds.chunks, name + " is chunked")
                    self.assertTrue(ds.fletcher32, name + " is checksummed")
            # Every resolved parameter of the law, from the study's defaults.
            tsmc = f["runs"]["tsmc_prototype"].attrs
            for key in ("alpha", "beta", "xi", "k1", "k2", "lambda", "rho", "k", "epsilon",
                        "friction_hat", "switching"):
                self.assertIn(key, tsmc)
            self.assertEqual(len(tsmc["k1"]), 6)

    def test_model_geometry(self):
        with h5py.File(self.two_threads, "r") as f:
            self.assertEqual(f["model/base_points"].shape, (6, 3))
            self.assertEqual(f["model/top_points"].shape, (6, 3))
            low, high = f["model/stroke"][:]
            self.assertLess(0, low)
            self.assertLess(low, high)
            # Base joints lie on the base plate (z = 0 in the base frame).
            radii = np.linalg.norm(f["model/base_points"][:, :2], axis=1)
            np.testing.assert_allclose(radii, radii[0], rtol=1e-6)

    def test_timeseries_of_the_first_k_trials(self):
        with h5py.File(self.two_threads, "r") as f:
            ts = f["timeseries"]
            np.testing.assert_array_equal(ts["trial_id"][:], [0, 1])
            n = 151  # 0.3 s at 500 Hz, both ends
            self.assertEqual(ts["t"].shape, (2, n))
            self.assertEqual(ts["q_des"].shape, (2, n, 6))
            np.testing.assert_allclose(ts["t"][1, 1] - ts["t"][1, 0], 2e-3)
            # The pulse of the study file: 5000 N on every leg for 0.1 <= t < 0.15 s.
            t, pulse = ts["t"][1], ts["disturbance"][1]
            on = (t >= 0.1 - 1e-9) & (t < 0.15 - 1e-9)
            np.testing.assert_array_equal(pulse[on], 5000.0)
            np.testing.assert_array_equal(pulse[~on], 0.0)
            g = ts["tsmc_prototype"]
            np.testing.assert_array_equal(g["samples"][:], [n, n])
            for name in ("q", "e", "qdot_meas", "force", "s", "leg_length", "friction"):
                self.assertEqual(g[name].shape, (2, n, 6), name)
                self.assertEqual(len(g[name].attrs["units"]), 6, name)
                self.assertEqual(len(g[name].attrs["columns"]), 6, name)
                self.assertIsNone(g[name].compression, name)
                self.assertTrue(g[name].fletcher32, name)
            np.testing.assert_allclose(g["e"][1], g["q"][1] - ts["q_des"][1], atol=1e-12)
            self.assertLess(np.max(g["constraint_error"][1]), 1e-6)
            # A law without a sliding surface logs NaN for s, one with it numbers.
            self.assertTrue(np.all(np.isnan(ts["computed_torque"]["s"][0])))
            self.assertTrue(np.all(np.isfinite(g["s"][0])))

    def test_a_long_signal_row_is_split_into_equal_chunks(self):
        # 5001 samples (5 s at 1 kHz), chunks of at most 4096 samples: two of 2501, so that the
        # writer does not fill and checksum a second chunk of 4096 for 905 samples.
        out = os.path.join(self.tmp.name, "long.h5")
        done = subprocess.run([CLI, "study", os.path.join(SOURCE, "tests", "data",
                                                          "plate-study.toml"),
                               "--out", out, "--trials", "1", "--set", "run.duration=5.0",
                               "--set", "run.log_rate=1000.0"],
                              capture_output=True, text=True, timeout=600)
        self.assertEqual(done.returncode, 0, done.stderr)
        with h5py.File(out, "r") as f:
            g = f["timeseries/tsmc_prototype"]
            self.assertEqual(g["q"].shape, (1, 5001, 6))
            self.assertEqual(g["q"].chunks, (1, 2501, 6))
            self.assertEqual(f["timeseries/q_des"].chunks, (1, 2501, 6))
            self.assertEqual(g["energy"].chunks, (1, 5001))
            self.assertTrue(np.all(np.isfinite(g["q"][0])))

    def test_same_numbers_whatever_the_thread_count(self):
        one = os.path.join(self.tmp.name, "one.h5")
        result = run_study(one, "--threads", "1")
        self.assertEqual(result.returncode, 0, result.stderr)
        with h5py.File(one, "r") as a, h5py.File(self.two_threads, "r") as b:
            for c in CONTROLLERS:
                for name in ("itse", "rms_force", "settling_time", "s_bound_final"):
                    np.testing.assert_array_equal(a["runs"][c][name][:], b["runs"][c][name][:])
                np.testing.assert_array_equal(a[f"timeseries/{c}/q"][:],
                                              b[f"timeseries/{c}/q"][:])
            np.testing.assert_array_equal(a["trials/seed"][:], b["trials/seed"][:])

    def test_stop_keeps_whole_trials_and_resume_completes(self):
        out = os.path.join(self.tmp.name, "stopped.h5")
        proc = subprocess.Popen([CLI, "study", STUDY, "--out", out, "--threads", "1",
                                 "--trials", "12", "--log-trials"],
                                stderr=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
        for line in proc.stderr:
            if line.startswith("[1/12]"):
                proc.send_signal(signal.SIGINT)
                break
        _, err = proc.communicate(timeout=600)
        self.assertEqual(proc.returncode, 130, err)
        self.assertIn("--resume", err)
        with h5py.File(out, "r") as f:
            n = f["trials/id"].shape[0]
            self.assertGreaterEqual(n, 1)
            self.assertLess(n, 12)
            for c in CONTROLLERS:
                self.assertEqual(f["runs"][c]["itse"].shape[0], n)
        resumed = subprocess.run([CLI, "study", STUDY, "--out", out, "--trials", "12", "--resume"],
                                 capture_output=True, text=True, timeout=600)
        self.assertEqual(resumed.returncode, 0, resumed.stderr)
        whole = os.path.join(self.tmp.name, "whole.h5")
        self.assertEqual(run_study(whole, "--trials", "12").returncode, 0)
        with h5py.File(out, "r") as a, h5py.File(whole, "r") as b:
            np.testing.assert_array_equal(a["trials/id"][:], np.arange(12))
            for c in CONTROLLERS:
                np.testing.assert_array_equal(a["runs"][c]["itse"][:], b["runs"][c]["itse"][:])

    def test_resume_drops_a_trial_cut_short_by_a_kill(self):
        # A kill between a trial's run rows and its own row leaves runs one row longer.
        out = os.path.join(self.tmp.name, "cut.h5")
        self.assertEqual(run_study(out, "--trials", "2").returncode, 0)
        with h5py.File(out, "r+") as f:
            f["trials/id"].resize(1, axis=0)
            for c in CONTROLLERS[:1]:
                ds = f["runs"][c]["itse"]
                ds.resize(3, axis=0)
                ds[2] = 99.0
        resumed = run_study(out, "--trials", "2", "--resume")
        self.assertEqual(resumed.returncode, 0, resumed.stderr)
        with h5py.File(out, "r") as f:
            np.testing.assert_array_equal(f["trials/id"][:], [0, 1])
            for c in CONTROLLERS:
                self.assertEqual(f["runs"][c]["itse"].shape, (2, 6))
            self.assertFalse(np.any(f["runs"][CONTROLLERS[0]]["itse"][:] == 99.0))

    def test_info_summarizes_the_file(self):
        info = subprocess.run([CLI, "info", self.two_threads], capture_output=True, text=True)
        self.assertEqual(info.returncode, 0, info.stderr)
        self.assertIn('study "short"', info.stdout)
        self.assertIn("trials: 4 of 4 (complete)", info.stdout)
        self.assertIn("signals kept for 2 trial(s)", info.stdout)
        for c in CONTROLLERS:
            self.assertRegex(info.stdout, re.escape(c) + r"\s+\S+\s+4/4\s")  # law, ok of all
        bad = subprocess.run([CLI, "info", STUDY], capture_output=True, text=True)
        self.assertEqual(bad.returncode, 2)
        self.assertIn("not a readable HDF5 file", bad.stderr)

    def test_info_names_each_controllers_law(self):
        # A controller named apart from its law: info's table shows both.
        with open(STUDY) as stream:
            text = stream.read()
        text = text.replace('model = "../../models/',
                            f'model = "{os.path.join(SOURCE, "models")}/')
        text = text.replace("[controllers.computed_torque]",
                            '[controllers.baseline]\nlaw = "computed_torque"')
        study = os.path.join(self.tmp.name, "named.toml")
        with open(study, "w") as stream:
            stream.write(text)
        out = os.path.join(self.tmp.name, "named.h5")
        done = subprocess.run([CLI, "study", study, "--out", out, "--trials", "1"],
                              capture_output=True, text=True, timeout=600)
        self.assertEqual(done.returncode, 0, done.stderr)
        info = subprocess.run([CLI, "info", out], capture_output=True, text=True)
        self.assertEqual(info.returncode, 0, info.stderr)
        self.assertRegex(info.stdout, r"controller\s+law\s+ok/runs")
        self.assertRegex(info.stdout, r"baseline\s+computed_torque\s+1/1\s")
        self.assertRegex(info.stdout, r"tsmc_prototype\s+tsmc_prototype\s+1/1\s")

    def test_refuses_to_replace_or_resume_a_different_study(self):
        again = run_study(self.two_threads)
        self.assertEqual(again.returncode, 2)
        self.assertIn("--overwrite", again.stderr)
        other = run_study(self.two_threads, "--resume", "--seed", "8")
        self.assertEqual(other.returncode, 2)
        self.assertIn("different study configuration", other.stderr)

    def simulate(self, out, *extra):
        return subprocess.run([CLI, "simulate", "--study", STUDY, "--controller", "tsmc_prototype",
                               "--duration", "0.05", "--out", out, *extra],
                              capture_output=True, text=True, timeout=600)

    def test_simulate_runs_a_trials_draws_or_the_nominal_conditions(self):
        with h5py.File(self.two_threads, "r") as f:
            study_params = {k: f["trials/params"][k][2] for k in f["trials/params"]}
            study_seed = f["trials/seed"][2]
        trial = os.path.join(self.tmp.name, "trial2.h5")
        result = self.simulate(trial, "--trial", "2")
        self.assertEqual(result.returncode, 0, result.stderr)
        with h5py.File(trial, "r") as f:
            np.testing.assert_array_equal(f["trials/id"][:], [2])
            self.assertEqual(f["trials/seed"][0], study_seed)
            self.assertEqual(len(f["trials/id"]), f.attrs["trials_planned"])  # complete
            for k, v in study_params.items():
                self.assertEqual(f["trials/params"][k][0], v, k)
        nominal = os.path.join(self.tmp.name, "nominal.h5")
        result = self.simulate(nominal, "--nominal")
        self.assertEqual(result.returncode, 0, result.stderr)
        with h5py.File(nominal, "r") as f:
            params = f["trials/params"]
            # The study's [plant] values: friction 1000 N, payload 100 kg, unscaled legs and noise.
            self.assertEqual(params["friction_coeff"][0], 1000.0)
            self.assertEqual(params["payload_mass"][0], 100.0)
            self.assertEqual(params["noise_std_scale"][0], 1.0)
            self.assertEqual(params["leg_mass_scale"][0], 1.0)
        bad = self.simulate(os.path.join(self.tmp.name, "bad.h5"), "--trial", "4")
        self.assertEqual(bad.returncode, 2)
        self.assertIn("trial 4 is not one of the study's 4 trials (0 .. 3)", bad.stderr)
        both = self.simulate(os.path.join(self.tmp.name, "both.h5"), "--trial", "1", "--nominal")
        self.assertEqual(both.returncode, 2)
        self.assertIn("--trial and --nominal exclude each other", both.stderr)


if __name__ == "__main__":
    unittest.main()
