"""The HDF5 results file, read with h5py as other tools will: the layout of DESIGN.md, the same
numbers whatever the thread count, a stopped study holding whole trials only and resuming to the
same numbers as an uninterrupted one, and refusing to replace a file without --overwrite.

Run by ctest with STEWARTLAB_CLI (the stewartlab executable) and STEWARTLAB_SOURCE_DIR set.
"""
import os
import signal
import subprocess
import tempfile
import unittest

import h5py
import numpy as np

CLI = os.environ["STEWARTLAB_CLI"]
SOURCE = os.environ["STEWARTLAB_SOURCE_DIR"]
STUDY = os.path.join(SOURCE, "tests", "data", "short-study.toml")
CONTROLLERS = ["computed_torque", "tsmc_prototype"]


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
            self.assertEqual(int(f.attrs["format_version"]), 1)
            self.assertEqual(f.attrs["study"], "short")
            self.assertEqual(int(f.attrs["seed"]), 7)
            self.assertEqual(int(f.attrs["complete"]), 1)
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
                self.assertEqual(g["status"].dtype, np.int8)
                self.assertIn("0=ok", g["status"].attrs.get("description", "") + g.attrs["status_mapping"])
                np.testing.assert_array_equal(g["status"][:], 0)
                for name in ("itse", "iae", "rms_error", "max_abs_error_final", "settling_time"):
                    self.assertEqual(g[name].shape, (4, 6), name)
                    self.assertEqual(g[name].attrs["columns"], "X,Y,Z,alpha,beta,gamma")
                for name in ("rms_force", "peak_force"):
                    self.assertEqual(g[name].shape, (4, 6))
                    self.assertEqual(g[name].attrs["columns"], "leg1,leg2,leg3,leg4,leg5,leg6")
                    self.assertEqual(g[name].attrs["units"], "N")
                self.assertEqual(g["wall_time"].shape, (4,))
                for name, ds in g.items():
                    self.assertTrue(ds.attrs["units"], name)
                    self.assertTrue(ds.attrs["description"], name)
                    self.assertIsNone(ds.maxshape[0], name + " is extendible")
                    self.assertIsNotNone(ds.chunks, name + " is chunked")

    def test_timeseries_of_the_first_k_trials(self):
        with h5py.File(self.two_threads, "r") as f:
            self.assertEqual(sorted(f["timeseries"].keys()), ["trial_0", "trial_1"])
            g = f["timeseries/trial_1/tsmc_prototype"]
            n = g["t"].shape[0]
            self.assertEqual(n, 151)  # 0.3 s at 500 Hz, both ends
            for name in ("q", "q_des", "e", "qdot_meas", "force", "s", "leg_length", "friction"):
                self.assertEqual(g[name].shape, (n, 6), name)
                self.assertTrue(g[name].attrs["units"], name)
                self.assertTrue(g[name].attrs["columns"], name)
                self.assertEqual(g[name].compression, "gzip", name)
            np.testing.assert_allclose(g["e"][:], g["q"][:] - g["q_des"][:], atol=1e-12)
            self.assertLess(np.max(g["constraint_error"][:]), 1e-6)
            np.testing.assert_allclose(g["t"][1] - g["t"][0], 2e-3)

    def test_same_numbers_whatever_the_thread_count(self):
        one = os.path.join(self.tmp.name, "one.h5")
        result = run_study(one, "--threads", "1")
        self.assertEqual(result.returncode, 0, result.stderr)
        with h5py.File(one, "r") as a, h5py.File(self.two_threads, "r") as b:
            for c in CONTROLLERS:
                for name in ("itse", "rms_force", "settling_time", "s_bound_final"):
                    np.testing.assert_array_equal(a["runs"][c][name][:], b["runs"][c][name][:])
                np.testing.assert_array_equal(a[f"timeseries/trial_0/{c}/q"][:],
                                              b[f"timeseries/trial_0/{c}/q"][:])
            np.testing.assert_array_equal(a["trials/seed"][:], b["trials/seed"][:])

    def test_stop_keeps_whole_trials_and_resume_completes(self):
        out = os.path.join(self.tmp.name, "stopped.h5")
        proc = subprocess.Popen([CLI, "study", STUDY, "--out", out, "--threads", "1",
                                 "--trials", "12"],
                                stderr=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
        for line in proc.stderr:
            if line.startswith("[1/12]"):
                proc.send_signal(signal.SIGINT)
                break
        _, err = proc.communicate(timeout=600)
        self.assertEqual(proc.returncode, 130, err)
        self.assertIn("--resume", err)
        with h5py.File(out, "r") as f:
            self.assertEqual(int(f.attrs["complete"]), 0)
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
            self.assertEqual(int(a.attrs["complete"]), 1)
            np.testing.assert_array_equal(a["trials/id"][:], np.arange(12))
            for c in CONTROLLERS:
                np.testing.assert_array_equal(a["runs"][c]["itse"][:], b["runs"][c]["itse"][:])

    def test_resume_drops_a_trial_cut_short_by_a_kill(self):
        # A kill between a trial's run rows and its own row leaves runs one row longer.
        out = os.path.join(self.tmp.name, "cut.h5")
        self.assertEqual(run_study(out, "--trials", "2").returncode, 0)
        with h5py.File(out, "r+") as f:
            f.attrs["complete"] = 0
            for c in CONTROLLERS[:1]:
                ds = f["runs"][c]["itse"]
                ds.resize(3, axis=0)
                ds[2] = 99.0
        resumed = run_study(out, "--trials", "2", "--resume")
        self.assertEqual(resumed.returncode, 0, resumed.stderr)
        with h5py.File(out, "r") as f:
            self.assertEqual(int(f.attrs["complete"]), 1)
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
            self.assertRegex(info.stdout, c + r"\s+ok 4")
        bad = subprocess.run([CLI, "info", STUDY], capture_output=True, text=True)
        self.assertEqual(bad.returncode, 2)
        self.assertIn("not a readable HDF5 file", bad.stderr)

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
            self.assertEqual(int(f.attrs["complete"]), 1)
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
