"""stewartlab.results against files the C++ writer made: layout, units, decoded statuses, rows
aligned by trial_id, the version-1 refusal, the geometry against the logged leg lengths; and
`stewartlab export`'s CSV round trip."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np
import pandas as pd

from results_support import PLATE_STUDY, SOURCE, run

sys.path.insert(0, os.path.join(SOURCE, "python"))
import stewartlab.results as sr  # noqa: E402
from stewartlab.kinematics import leg_lengths  # noqa: E402

SHARED = tempfile.TemporaryDirectory()  # the plate study's file, which both classes read
PLATE_FILE = os.path.join(SHARED.name, "plate.h5")


def setUpModule():
    done = run("study", PLATE_STUDY, "--out", PLATE_FILE)
    assert done.returncode == 0, done.stderr


def tearDownModule():
    SHARED.cleanup()


class ReaderTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.path = PLATE_FILE
        cls.r = sr.open(cls.path)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_runs_are_tidy_with_units_and_decoded_status(self):
        runs = self.r.runs
        self.assertEqual(list(runs.columns), ["trial_id", "controller", "law", "status",
                                              "metric", "axis", "value", "units"])
        itse = runs[(runs.metric == "itse") & (runs.controller == "computed_torque")]
        self.assertEqual(len(itse), 12 * 6)
        self.assertEqual(set(itse[itse.axis == "X"].units), {"m^2 s"})
        self.assertEqual(set(itse[itse.axis == "gamma"].units), {"rad^2 s"})
        self.assertEqual(set(runs[runs.metric == "peak_force"].axis),
                         {f"leg{i}" for i in range(1, 7)})
        self.assertEqual(set(runs[runs.metric == "duration"].axis), {""})
        self.assertEqual(set(runs.status), {"ok"})
        # The same numbers h5py reads, row k of /runs being trial_id[k].
        with h5py.File(self.path, "r", swmr=True) as f:
            raw = f["runs/computed_torque/itse"][:]
            ids = f["runs/computed_torque/trial_id"][:]
        wide = itse.pivot(index="trial_id", columns="axis", values="value")
        np.testing.assert_array_equal(wide.loc[ids, ["X", "Y", "Z", "alpha", "beta", "gamma"]]
                                      .to_numpy(), raw)

    def test_trials_config_model_and_completeness(self):
        trials = self.r.trials
        self.assertEqual(list(trials.trial_id), list(range(12)))
        self.assertEqual(trials.seed.dtype, np.uint64)
        self.assertIn("friction_coeff", trials.columns)
        self.assertEqual(self.r.trial_units["friction_coeff"], "N")
        low, high = 800.0, 1200.0
        self.assertTrue(((trials.friction_coeff >= low) & (trials.friction_coeff <= high)).all())
        self.assertEqual(self.r.config["study"]["name"], "plate")
        self.assertEqual(self.r.config["study"]["trials"], 12)
        self.assertEqual(self.r.model.base_points.shape, (6, 3))
        self.assertTrue(self.r.completeness.complete)
        self.assertEqual(self.r.laws, {"tsmc_prototype": "tsmc_prototype",
                                       "computed_torque": "computed_torque"})
        self.assertTrue(self.r.sweeps.empty)

    def test_timeseries_of_one_trial(self):
        ts = self.r.timeseries(4)
        self.assertEqual(self.r.timeseries_trials, [0, 1, 2, 3, 4])
        self.assertEqual(set(ts.controller), {"tsmc_prototype", "computed_torque"})
        self.assertEqual(self.r.timeseries_units["force_leg3"], "N")
        self.assertEqual(self.r.timeseries_units["e_alpha"], "rad")
        one = ts[ts.controller == "tsmc_prototype"]
        np.testing.assert_allclose(one.e_X, one.q_X - one.q_des_X, atol=1e-12)
        with self.assertRaisesRegex(sr.InputError, "no signals of trial 7"):
            self.r.timeseries(7)

    def test_geometry_gives_the_logged_leg_lengths(self):
        # /model and the pose alone give the legs (what the animation draws), independently of
        # the simulation's own kinematics.
        one = self.r.timeseries(0, ["computed_torque"])
        q = one[[f"q_{a}" for a in ("X", "Y", "Z", "alpha", "beta", "gamma")]].to_numpy()
        logged = one[[f"leg_length_leg{i}" for i in range(1, 7)]].to_numpy()
        np.testing.assert_allclose(leg_lengths(self.r.model, q), logged, atol=1e-9)

    def test_rows_align_by_trial_id(self):
        # simulate --trial 7 writes one trial whose id is 7: runs and trials meet on it.
        path = os.path.join(self.tmp.name, "seven.h5")
        done = run("simulate", "--study", PLATE_STUDY, "--controller", "tsmc_prototype",
                   "--trial", "7", "--out", path)
        self.assertEqual(done.returncode, 0, done.stderr)
        seven = sr.open(path)
        self.assertEqual(list(seven.trials.trial_id), [7])
        self.assertEqual(set(seven.runs.trial_id), {7})
        self.assertEqual(seven.timeseries_trials, [7])
        merged = seven.runs.merge(self.r.trials, on="trial_id", suffixes=("", "_study"))
        self.assertEqual(len(merged), len(seven.runs))
        self.assertEqual(int(seven.trials.seed[0]), int(self.r.trials.seed[7]))
        itse = seven.metric("tsmc_prototype", "itse")[0]
        np.testing.assert_allclose(itse, self.r.metric("tsmc_prototype", "itse")[7], rtol=1e-12)

    def test_version_1_and_foreign_files_are_refused(self):
        v1 = os.path.join(self.tmp.name, "v1.h5")
        with h5py.File(v1, "w") as f:
            f.attrs["format"] = "stewartlab-results"
            f.attrs["format_version"] = 1
        with self.assertRaisesRegex(sr.InputError, "format version 1; this reader reads "
                                    "version 2"):
            sr.open(v1)
        other = os.path.join(self.tmp.name, "other.h5")
        with h5py.File(other, "w") as f:
            f["x"] = 1
        with self.assertRaisesRegex(sr.InputError, "not a stewartlab results file"):
            sr.open(other)

    def test_failed_runs_are_decoded(self):
        path = os.path.join(self.tmp.name, "failed.h5")
        shutil.copy(self.path, path)
        with h5py.File(path, "r+") as f:
            status = f["runs/tsmc_prototype/status"]
            codes = status[:]
            codes[3] = h5py.check_enum_dtype(status.dtype)["diverged"]
            status[:] = codes
        failed = sr.open(path)
        self.assertEqual(failed.status("tsmc_prototype")[3], "diverged")
        outcomes = failed.outcomes
        self.assertEqual(outcomes[outcomes.status == "diverged"].trial_id.tolist(), [3])


class ExportTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.path = PLATE_FILE

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_round_trip(self):
        out = os.path.join(self.tmp.name, "csv")
        done = run("export", self.path, "--csv", out, "--timeseries")
        self.assertEqual(done.returncode, 0, done.stderr)
        r = sr.open(self.path)
        runs = pd.read_csv(os.path.join(out, "runs.csv"), keep_default_na=False,
                           na_values={"value": [""]}, dtype={"axis": str},
                           float_precision="round_trip")
        expected = r.runs.astype({c: str for c in ("controller", "law", "status", "metric",
                                                   "axis", "units")})
        pd.testing.assert_frame_equal(runs.drop(columns="value"),
                                      expected.drop(columns="value"))
        np.testing.assert_array_equal(runs.value.to_numpy(), expected.value.to_numpy())
        trials = pd.read_csv(os.path.join(out, "trials.csv"), dtype={"seed": np.uint64},
                             float_precision="round_trip")
        # (a parameter that is not drawn, all 0, reads back as integers)
        pd.testing.assert_frame_equal(trials, r.trials, check_dtype=False)
        ts = pd.read_csv(os.path.join(out, "timeseries", "trial-2.csv"),
                         float_precision="round_trip")
        np.testing.assert_array_equal(ts.force_leg1.to_numpy(), r.timeseries(2).force_leg1)
        self.assertEqual(sorted(os.listdir(os.path.join(out, "timeseries"))),
                         [f"trial-{k}.csv" for k in range(5)])
        units = pd.read_csv(os.path.join(out, "units.csv"))
        row = units[(units.file == "trials.csv") & (units.column == "friction_coeff")]
        self.assertEqual(row.units.tolist(), ["N"])
        with open(os.path.join(out, "config.toml"), encoding="utf-8") as stream:
            self.assertIn("name = 'plate'", stream.read())

    def test_help_and_bad_input(self):
        helped = run("export", "--help")
        self.assertEqual(helped.returncode, 0)
        self.assertIn("--csv DIR", helped.stdout)
        missing = run("export", os.path.join(self.tmp.name, "none.h5"), "--csv", self.tmp.name)
        self.assertEqual(missing.returncode, 2)
        self.assertIn("no such file", missing.stderr)
        no_dir = run("export", self.path)
        self.assertEqual(no_dir.returncode, 2)
        self.assertIn("--csv", no_dir.stderr)
        text = os.path.join(self.tmp.name, "a-file")
        open(text, "w").close()
        onto_file = run("export", self.path, "--csv", text)
        self.assertEqual(onto_file.returncode, 2)
        self.assertIn("is a file, not a folder", onto_file.stderr)
        self.assertNotIn("Traceback", onto_file.stderr)

    def test_module_is_the_same_command(self):
        out = os.path.join(self.tmp.name, "by-module")
        env = dict(os.environ, PYTHONPATH=os.path.join(SOURCE, "python"))
        done = subprocess.run([sys.executable, "-m", "stewartlab.export", self.path, "--csv",
                               out], capture_output=True, text=True, env=env, timeout=600)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertTrue(os.path.exists(os.path.join(out, "runs.csv")))
        self.assertFalse(os.path.exists(os.path.join(out, "timeseries")))


if __name__ == "__main__":
    unittest.main()
