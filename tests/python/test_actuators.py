"""The actuators and sensor sources in a results file: a study with force limits, a drawn
control delay, a drawn friction-estimate scale and pose noise records each draw in /trials/params
with its unit and distribution; its timeseries hold, for every kept trial, forces equal to the
commands shifted by that trial's delay and clipped to the limit; /runs records the time at the
limit and the peak demand; the file is the same with one thread or two; and a bad value of each
new key exits 2 naming it.

Run by ctest with STEWARTLAB_CLI (the stewartlab executable) and STEWARTLAB_SOURCE_DIR set.
"""
import os
import tempfile
import unittest

import numpy as np

from results_support import PLATE_STUDY, differences, open_results, run

LIMIT = 20000.0  # N: the demo's PID, started 5 cm off, asks for ten times this
STUDY = f"""extends = "{PLATE_STUDY}"
name = "actuators"
trials = 6
timeseries = 4

[run]
log_rate = 1000.0
start_pose = [0.0, 0.0, 2.05, 0.0, 0.0, 0.0]

[plant]
force_limit = {LIMIT}

[sensor]
pose_noise_std = 1e-5

[uncertainty]
control_delay = [0, 3]
friction_hat_scale = [0.5, 1.5]
pose_noise_scale = [0.5, 2.0]

[controllers.leg_pid]

[controllers.computed_torque]
"""


class ActuatorsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.study = os.path.join(cls.tmp.name, "actuators.toml")
        with open(cls.study, "w", encoding="utf-8") as stream:
            stream.write(STUDY)
        cls.out = {}
        for threads in (1, 2):
            out = os.path.join(cls.tmp.name, f"threads{threads}.h5")
            done = run("study", cls.study, "--out", out, "--threads", str(threads))
            assert done.returncode == 0, done.stderr
            cls.out[threads] = out

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_draws_are_recorded_with_unit_and_distribution(self):
        with open_results(self.out[1]) as f:
            params = f["trials/params"]
            delay = params["control_delay"]
            self.assertEqual(delay.attrs["units"], "control periods")
            self.assertEqual(delay.attrs["distribution"],
                             "uniform(low=-0.5, high=3.5), rounded to the nearest whole number")
            values = delay[:]
            np.testing.assert_array_equal(values, np.round(values))
            self.assertTrue(((values >= 0) & (values <= 3)).all(), values)
            scale = params["friction_hat_scale"]
            self.assertEqual(scale.attrs["units"], "1")
            self.assertEqual(scale.attrs["distribution"], "uniform(low=0.5, high=1.5)")
            self.assertTrue(((scale[:] >= 0.5) & (scale[:] <= 1.5)).all())
            self.assertEqual(params["pose_noise_scale"].attrs["distribution"],
                             "uniform(low=0.5, high=2)")

    def test_forces_are_the_commands_delayed_and_limited(self):
        with open_results(self.out[1]) as f:
            delays = f["trials/params/control_delay"][:].astype(int)
            kept = f["timeseries/trial_id"][:]
            t = f["timeseries/t"][0]
            dt = t[1] - t[0]
            for c in f.attrs["controllers"]:
                ts, runs = f["timeseries"][c], f["runs"][c]
                self.assertEqual(list(runs["saturation_time"].attrs["units"]), ["s"] * 6)
                peak, demanded = runs["peak_force"][:], runs["peak_demanded_force"][:]
                saturation = runs["saturation_time"][:]
                self.assertTrue((peak <= LIMIT).all(), c)
                self.assertTrue((saturation >= 0).all(), c)
                for row, trial in enumerate(kept):
                    n = ts["samples"][row]
                    force, command = ts["force"][row, :n], ts["force_command"][row, :n]
                    d = delays[trial]
                    shifted = np.vstack([np.zeros((d, 6)), command[:n - d]])
                    np.testing.assert_array_equal(force, np.clip(shifted, -LIMIT, LIMIT),
                                                  err_msg=f"{c}, trial {trial}, delay {d}")
                    np.testing.assert_array_equal(demanded[trial], np.abs(command).max(axis=0))
                    # Every sample but the last is held for a period.
                    clipped = (np.abs(shifted[:-1]) > LIMIT).sum(axis=0) * dt
                    np.testing.assert_allclose(saturation[trial], clipped, rtol=0, atol=1e-9,
                                               err_msg=f"{c}, trial {trial}")
            # The PID, 5 cm off, is beyond the limit at the start of every run.
            self.assertTrue((f["runs/leg_pid/saturation_time"][:] > 0).any(axis=1).all())

    def test_the_file_is_the_same_whatever_the_thread_count(self):
        self.assertEqual(differences(self.out[1], self.out[2]), [])

    def test_bad_values_exit_2_naming_the_key(self):
        cases = [
            ("[plant]\nforce_limit = 0.0\n", "plant.force_limit", "L > 0"),
            ("[plant]\ncontrol_delay = -2\n", "plant.control_delay", "0 .. 10000"),
            ("[uncertainty]\ncontrol_delay = [0, 1.5]\n", "uncertainty.control_delay",
             "whole numbers"),
            ("[uncertainty]\nfriction_hat_scale = -1.0\n", "uncertainty.friction_hat_scale",
             "must not go below 0"),
            ("[uncertainty]\npose_noise_scale = -1.0\n", "uncertainty.pose_noise_scale",
             "must not go below 0"),
        ]
        for text, key, allowed in cases:
            with self.subTest(key=key):
                bad = os.path.join(self.tmp.name, "bad.toml")
                with open(bad, "w", encoding="utf-8") as stream:
                    stream.write(f'extends = "{PLATE_STUDY}"\n{text}')
                out = os.path.join(self.tmp.name, "bad.h5")
                done = run("study", bad, "--out", out)
                self.assertEqual(done.returncode, 2, done.stderr)
                self.assertIn(f"'{key}'", done.stderr)
                self.assertIn(allowed, done.stderr)
                self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
