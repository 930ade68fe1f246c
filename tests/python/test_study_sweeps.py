"""Studies at scale: [sweep] variants against the same settings written by hand, --set,
--controllers, growing a study with --resume --trials N, --only-trial, and the progress output;
each with its bad input (exit 2 naming the key or option, no file written).

Run by ctest with STEWARTLAB_CLI and STEWARTLAB_SOURCE_DIR set."""
import os
import pty
import subprocess
import sys
import unittest

import h5py
import numpy as np

from results_support import (CLI, PLATE_STUDY, REPORT, SOURCE, TempDirTest, differences,
                             open_results, reseal, run)

sys.path.insert(0, os.path.join(SOURCE, "python"))
import stewartlab.results as sr  # noqa: E402

SWEEP_ATTRIBUTES = ("base_controller", "sweep_keys", "sweep_values")


def write(path, text):
    with open(path, "w") as stream:
        stream.write(text)
    return path


def sweep_rows(path):
    """stewartlab.results' sweeps table of `path` as (controller, base, key, value) tuples."""
    return [tuple(row) for row in sr.open(path).sweeps.itertuples(index=False)]


def run_datasets(path, group):
    """Every dataset under /runs/<group> and /timeseries/<group>, by its name below the group."""
    found = {}
    with open_results(path) as f:
        for top in ("runs", "timeseries"):
            g = f[top][group]
            for name in g:
                if name != "wall_time":
                    found[f"{top}/{name}"] = g[name][()]
    return found


class SweepTest(TempDirTest):
    def study(self, name, body, trials=3):
        return write(self.path(name + ".toml"),
                     f'extends = "{PLATE_STUDY}"\nname = "sweep"\ntrials = {trials}\n{body}')

    def assert_equal_runs(self, a, group_a, b, group_b):
        da, db = run_datasets(a, group_a), run_datasets(b, group_b)
        self.assertEqual(sorted(da), sorted(db))
        for name in da:
            self.assertTrue(np.array_equal(da[name], db[name], equal_nan=da[name].dtype.kind == "f"),
                            f"{group_a} {name}")

    def test_controller_sweep_equals_the_variants_written_by_hand(self):
        swept = self.study("swept", '[sweep]\n"controllers.tsmc_prototype.k1" = [20000, 1000]\n'
                                    '"controllers.tsmc_prototype.epsilon" = [1e-2, 1e-3]\n')
        names = ["tsmc_prototype[k1=1000,epsilon=0.001]", "tsmc_prototype[k1=1000,epsilon=0.01]",
                 "tsmc_prototype[k1=20000,epsilon=0.001]", "tsmc_prototype[k1=20000,epsilon=0.01]"]
        by_hand = "[controllers]\n"
        for k1, eps in ((1000, 0.001), (1000, 0.01), (20000, 0.001), (20000, 0.01)):
            name = f"tsmc_prototype[k1={k1},epsilon={eps}]"
            by_hand += (f'[controllers."{name}"]\nlaw = "tsmc_prototype"\nk1 = {k1}\n'
                        f'epsilon = {eps}\n')
        by_hand += "[controllers.computed_torque]\n"
        hand = self.study("hand", by_hand)
        out_s, out_h = self.path("swept.h5"), self.path("hand.h5")
        for study, out in ((swept, out_s), (hand, out_h)):
            done = run("study", study, "--out", out, "--quiet")
            self.assertEqual(done.returncode, 0, done.stderr)
        found = [d for d in differences(out_s, out_h)
                 if d != "/ attribute config" and d.split(" attribute ")[-1] not in SWEEP_ATTRIBUTES]
        self.assertEqual(found, [])
        with open_results(out_s) as f:
            self.assertEqual(list(f.attrs["controllers"]), names + ["computed_torque"])
            g = f["runs"][names[1]]
            self.assertEqual(g.attrs["base_controller"], "tsmc_prototype")
            self.assertEqual(list(g.attrs["sweep_keys"]), ["controllers.tsmc_prototype.k1",
                                                          "controllers.tsmc_prototype.epsilon"])
            self.assertEqual(g.attrs["sweep_values"].dtype, np.float64)
            np.testing.assert_array_equal(g.attrs["sweep_values"], [1000.0, 0.01])
            for attribute in SWEEP_ATTRIBUTES:
                self.assertNotIn(attribute, f["runs"]["computed_torque"].attrs)
            # The gain reached the runs: the variants differ.
            self.assertFalse(np.array_equal(f["runs"][names[0]]["itse"][()],
                                            f["runs"][names[2]]["itse"][()]))

    def test_a_sensor_key_makes_variants_of_every_controller_that_reach_the_run(self):
        swept = self.study("sensor", '[sweep]\n"sensor.velocity_noise_power" = [4e-9, 1e-9]\n')
        out = self.path("sensor.h5")
        done = run("study", swept, "--out", out, "--quiet")
        self.assertEqual(done.returncode, 0, done.stderr)
        with open_results(out) as f:
            self.assertEqual(list(f.attrs["controllers"]), [
                "tsmc_prototype[sensor.velocity_noise_power=1e-09]",
                "tsmc_prototype[sensor.velocity_noise_power=4e-09]",
                "computed_torque[sensor.velocity_noise_power=1e-09]",
                "computed_torque[sensor.velocity_noise_power=4e-09]"])
            self.assertEqual(f["runs/computed_torque[sensor.velocity_noise_power=4e-09]"]
                             .attrs["base_controller"], "computed_torque")
        for power in ("1e-09", "4e-09"):
            hand = self.study("sensor" + power, f"[sensor]\nvelocity_noise_power = {power}\n"
                              "[controllers]\n" + "".join(
                                  f'[controllers."{c}[sensor.velocity_noise_power={power}]"]\n'
                                  f'law = "{c}"\n' for c in ("tsmc_prototype", "computed_torque")))
            out_h = self.path(f"sensor{power}.h5")
            done = run("study", hand, "--out", out_h, "--quiet")
            self.assertEqual(done.returncode, 0, done.stderr)
            for c in ("tsmc_prototype", "computed_torque"):
                name = f"{c}[sensor.velocity_noise_power={power}]"
                self.assert_equal_runs(out, name, out_h, name)
        a = run_datasets(out, "computed_torque[sensor.velocity_noise_power=1e-09]")
        b = run_datasets(out, "computed_torque[sensor.velocity_noise_power=4e-09]")
        self.assertFalse(np.array_equal(a["runs/itse"], b["runs/itse"]))

    def test_a_one_key_sweep_is_read_by_results_export_and_the_report(self):
        """A one-key sweep's sweep_values used to be a scalar, which only `info` read."""
        swept = self.study("one", '[sweep]\n"controllers.tsmc_prototype.k1" = [5000, 1000]\n',
                           trials=2)
        out = self.path("one.h5")
        done = run("study", swept, "--out", out, "--quiet")
        self.assertEqual(done.returncode, 0, done.stderr)
        variants = ["tsmc_prototype[k1=1000]", "tsmc_prototype[k1=5000]"]
        with open_results(out) as f:
            for k1, c in zip((1000.0, 5000.0), variants):
                self.assertEqual(f["runs"][c].attrs["sweep_values"].shape, (1,))
                np.testing.assert_array_equal(f["runs"][c].attrs["sweep_values"], [k1])
        expected = [(c, "tsmc_prototype", "controllers.tsmc_prototype.k1", k1)
                    for c, k1 in zip(variants, (1000.0, 5000.0))]
        self.assertEqual(sweep_rows(out), expected)
        csv = self.path("one-csv")
        done = run("export", out, "--csv", csv)
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(os.path.join(csv, "sweeps.csv")) as stream:
            lines = [line.split(",") for line in stream.read().splitlines()]
        self.assertEqual(lines[0], ["controller", "base_controller", "key", "value"])
        self.assertEqual([(*row[:3], float(row[3])) for row in lines[1:]], expected)
        report = self.path("one-report")
        done = subprocess.run([REPORT, out, "--out", report], capture_output=True, text=True,
                              timeout=600)
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(os.path.join(report, "index.html"), encoding="utf-8") as stream:
            self.assertIn("Sweep: medians of ok runs per controller", stream.read())
        # A file written before, with the scalar, reads the same.
        with h5py.File(out, "r+") as f:
            for k1, c in zip((1000.0, 5000.0), variants):
                del f["runs"][c].attrs["sweep_values"]
                f["runs"][c].attrs["sweep_values"] = k1
                reseal(f["runs"][c])
        self.assertEqual(sweep_rows(out), expected)

    def test_bad_sweeps_exit_2_naming_the_key(self):
        cases = {
            '"controllers.tsmc_prototype.k9" = [1, 2]': "k9",
            '"controllers.tsmc_prototype.k1" = ["big"]': "controllers.tsmc_prototype.k1",
            '"controllers.tsmc_prototype.k1" = []': "controllers.tsmc_prototype.k1",
            '"controllers.tsmc_prototype.k1" = [1000, -5]': "controllers.tsmc_prototype.k1",
            '"controllers.tsmc_prototype.k1" = [1000, 1000]': "appears twice",
            '"controllers.pid.kp" = [1, 2]': "no controller 'pid'",
            '"run.duration" = [1, 2]': "run.duration",
            '"plant.friction" = [800, 1200]': "uncertainty.friction_coeff",
            '"plant.payload.mass" = [1e30]': "plant.payload.mass",
            '"controllers.tsmc_prototype" = [1]': "controllers.NAME.KEY",
        }
        for line, named in cases.items():
            study = self.study("bad", f"[sweep]\n{line}\n")
            out = self.path("bad.h5")
            done = run("study", study, "--out", out)
            self.assertEqual(done.returncode, 2, f"{line}: {done.stderr}")
            self.assertIn("[sweep]", done.stderr, line)
            self.assertIn(named, done.stderr, line)
            self.assertFalse(os.path.exists(out), line)

    def test_set_replaces_a_key_like_the_file_and_records_it(self):
        by_set, by_file = self.path("set.h5"), self.path("file.h5")
        done = run("study", PLATE_STUDY, "--out", by_set, "--trials", "2", "--quiet",
                   "--set", "plant.friction=500", "--set", "run.start_pose=[0,0,2,0,0,0.01]")
        self.assertEqual(done.returncode, 0, done.stderr)
        study = self.study("set", "[plant]\nfriction = 500.0\n[run]\n"
                                  "start_pose = [0.0, 0.0, 2.0, 0.0, 0.0, 0.01]\n", trials=2)
        done = run("study", study, "--out", by_file, "--quiet")
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertEqual([d for d in differences(by_set, by_file)
                          if d not in ("/ attribute config", "/ attribute study")], [])
        with open_results(by_set) as f:
            self.assertIn("friction = 500.0", f.attrs["config"])
        # simulate takes it too.
        sim = self.path("sim.h5")
        done = run("simulate", "--study", PLATE_STUDY, "--controller", "computed_torque", "--out",
                   sim, "--set", "plant.friction=500")
        self.assertEqual(done.returncode, 0, done.stderr)

    def test_bad_set_and_controllers_exit_2_naming_them(self):
        out = self.path("bad.h5")
        cases = [
            (["--set", "plant.friction=-5"], "--set plant.friction=-5"),
            (["--set", "plant.frction=5"], "plant.frction"),
            (["--set", "plant.friction"], "KEY=VALUE"),
            (["--set", "plant.friction=[1,"], "--set plant.friction=[1,"),
            (["--set", "plant.friction.x=1"], "'plant.friction' is a value"),
            (["--controllers", "nope"], "the study has: tsmc_prototype, computed_torque"),
            (["--controllers", "tsmc_prototype,"], "--controllers"),
            (["--only-trial", "12"], "trial 12"),
            (["--only-trial", "1", "--resume"], "--only-trial"),
        ]
        for command in ("study", "simulate"):
            for args, named in cases:
                if command == "simulate" and args[0] != "--set":
                    continue
                target = ([PLATE_STUDY] if command == "study"
                          else ["--study", PLATE_STUDY, "--controller", "computed_torque"])
                done = run(command, *target, "--out", out, *args)
                self.assertEqual(done.returncode, 2, f"{command} {args}: {done.stderr}")
                self.assertIn(named, done.stderr, args)
                self.assertFalse(os.path.exists(out), args)

    def test_controllers_runs_a_subset_in_its_order(self):
        out = self.path("subset.h5")
        done = run("study", PLATE_STUDY, "--out", out, "--trials", "2", "--quiet",
                   "--controllers", "computed_torque")
        self.assertEqual(done.returncode, 0, done.stderr)
        with open_results(out) as f:
            self.assertEqual(list(f.attrs["controllers"]), ["computed_torque"])

    def test_a_grown_study_equals_one_planned_that_large(self):
        grown, whole = self.path("grown.h5"), self.path("whole.h5")
        for args in (("--out", grown, "--trials", "5"), ("--out", grown, "--trials", "12",
                                                           "--resume"), ("--out", whole)):
            done = run("study", PLATE_STUDY, "--quiet", *args)
            self.assertEqual(done.returncode, 0, done.stderr)
        self.assertEqual(differences(grown, whole), [])
        # Fewer trials, a Latin hypercube, another configuration: refused, the file kept.
        lhs = self.path("lhs.h5")
        done = run("study", PLATE_STUDY, "--out", lhs, "--trials", "3", "--quiet",
                   "--set", 'uncertainty.sampling="latin_hypercube"')
        self.assertEqual(done.returncode, 0, done.stderr)
        refusals = [
            ((grown, "--trials", "6"), "drop some"),
            ((lhs, "--trials", "6", "--set", "uncertainty.sampling=latin_hypercube"),
             "Latin hypercube"),
            ((grown, "--set", "plant.friction=900"), "differing keys: study.plant.friction"),
        ]
        for args, named in refusals:
            done = run("study", PLATE_STUDY, "--resume", "--out", *args)
            self.assertEqual(done.returncode, 2, f"{args}: {done.stderr}")
            self.assertIn(named, done.stderr, args)
        with open_results(grown) as f:
            self.assertEqual(f["trials/id"].shape[0], 12)

    def test_only_trial_replays_the_study_row_with_its_signals(self):
        study, replay = self.path("study.h5"), self.path("replay.h5")
        done = run("study", PLATE_STUDY, "--out", study, "--quiet")
        self.assertEqual(done.returncode, 0, done.stderr)
        done = run("study", PLATE_STUDY, "--out", replay, "--only-trial", "7", "--quiet")
        self.assertEqual(done.returncode, 0, done.stderr)
        with open_results(study) as a, open_results(replay) as b:
            self.assertEqual(list(b["trials/id"][()]), [7])
            self.assertEqual(b["trials/seed"][0], a["trials/seed"][7])
            for name in a["trials/params"]:
                self.assertEqual(b["trials/params"][name][0], a["trials/params"][name][7], name)
            for c in a.attrs["controllers"]:
                for name in a["runs"][c]:
                    if name in ("wall_time", "trial_id"):
                        continue
                    x, y = a["runs"][c][name][7], b["runs"][c][name][0]
                    self.assertTrue(np.array_equal(x, y, equal_nan=np.asarray(x).dtype.kind == "f"),
                                    f"{c}/{name}")
                # The study kept the signals of its first 5 trials only; the replay keeps them.
                self.assertEqual(list(b["timeseries/trial_id"][()]), [7])
                self.assertTrue(np.isfinite(b["timeseries"][c]["e"][0, 0]).all())


class ProgressTest(TempDirTest):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.wild = write(cls.path("wild.toml"),
                         f'extends = "{PLATE_STUDY}"\nname = "wild"\ntrials = 3\n'
                         '[controllers.computed_torque]\n'
                         '[controllers.wild]\nlaw = "tsmc_prototype"\nk1 = 1e12\n')

    def out(self):
        path = os.path.join(self.tmp.name, "p.h5")
        if os.path.exists(path):
            os.remove(path)
        return path

    def test_plain_lines_off_a_terminal_show_failures(self):
        done = run("study", self.wild, "--out", self.out())
        self.assertEqual(done.returncode, 0, done.stderr)
        lines = done.stderr.splitlines()
        progress = [line for line in lines if line.startswith("progress: ")]
        self.assertTrue(progress, done.stderr)
        self.assertIn("6/6 runs (100%)", progress[-1])
        self.assertIn("3 failed", progress[-1])
        self.assertIn("runs/s", progress[-1])
        self.assertIn("ETA", progress[-1])
        self.assertIn("failed: trial 0, wild: stroke_limit", done.stderr)
        self.assertNotIn("\r", done.stderr)

    def test_quiet_and_log_trials(self):
        quiet = run("study", self.wild, "--out", self.out(), "--quiet")
        self.assertEqual(quiet.returncode, 0, quiet.stderr)
        self.assertNotIn("progress:", quiet.stderr)
        self.assertNotIn("failed: trial", quiet.stderr)
        logged = run("study", self.wild, "--out", self.out(), "--log-trials")
        self.assertEqual(logged.returncode, 0, logged.stderr)
        trials = [line for line in logged.stderr.splitlines() if line.startswith("[")]
        self.assertEqual(len(trials), 3, logged.stderr)
        self.assertTrue(trials[0].startswith("[1/3] trial 0: computed_torque ok wild stroke_limit"))
        self.assertNotIn("progress:", logged.stderr)
        both = run("study", self.wild, "--out", self.out(), "--quiet", "--log-trials")
        self.assertEqual(both.returncode, 2, both.stderr)

    def test_a_terminal_gets_a_live_bar(self):
        master, slave = pty.openpty()
        proc = subprocess.Popen([CLI, "study", self.wild, "--out", self.out()],
                                stdout=subprocess.DEVNULL, stderr=slave)
        os.close(slave)
        text = b""
        while True:
            try:
                chunk = os.read(master, 4096)
            except OSError:  # the terminal closed with the process
                break
            if not chunk:
                break
            text += chunk
        proc.wait(timeout=600)
        os.close(master)
        self.assertEqual(proc.returncode, 0, text)
        screen = text.decode()
        self.assertIn("\r[", screen)
        self.assertIn("6/6 runs (100%)", screen)
        self.assertNotIn("progress: ", screen)


if __name__ == "__main__":
    unittest.main()
