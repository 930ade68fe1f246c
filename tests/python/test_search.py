"""`stewartlab search`: on the robustness study's box (task-space plant), the worst TSMC final
error found with 40 evaluations is at least as bad as the worst of 200 random trials; the search
file is an ordinary results file (every draw recorded, trial 0's seed for every evaluation) that
`info` reads; the printed command replays the worst run to the same number; the file does not
depend on the thread count; the worst point's re-runs on K noise seeds are a study's trials
0..K-1 at that point, and `--verify simbody` is the replay on the closed chain; the file records
the objective's kind (a requirement named like a metric is read as the one searched) and the
batches, and stewartlab.search refuses a file without them; bad input is exit 2.

Run by ctest with STEWARTLAB_CLI and STEWARTLAB_SOURCE_DIR set."""
import os
import re
import shlex
import shutil
import sys
import unittest

import h5py
import numpy as np

from results_support import CLI, SANITIZED, SOURCE, TempDirTest, reseal, run

sys.path.insert(0, os.path.join(SOURCE, "python"))
import stewartlab.results as sr  # noqa: E402
import stewartlab.search as ss  # noqa: E402

ROBUSTNESS = os.path.join(SOURCE, "studies", "robustness.toml")
# Under the sanitizers, where a run costs ten times as much, the class's search runs 1.5 s runs:
# what it checks there is the file and the commands, which the run's length does not change.
SHORT_RUNS = ["--set", "run.duration=1.5"] if SANITIZED else []


def final_error(path, controller="tsmc_prototype"):
    """Per trial: max |e| over the final window on X, Y, Z (the search's final_error)."""
    with h5py.File(path, "r") as f:
        return f[f"runs/{controller}/max_abs_error_final"][:, :3].max(axis=1)


def worst_line(stdout):
    return next(line for line in stdout.splitlines() if line.startswith("worst: "))


def noise_line(stdout):
    return next(line for line in stdout.splitlines() if line.startswith("noise seeds: "))


def noise_range(line):
    """(min, median, max) of a "noise seeds:" line."""
    found = re.search(r"min (\S+), median (\S+), max (\S+) ", line)
    return tuple(float(v) for v in found.groups())


def replay_words(stdout):
    line = next(line for line in stdout.splitlines() if line.startswith("replay: "))
    return shlex.split(line[len("replay: "):])


class SearchTest(TempDirTest):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.out = cls.path("search.h5")
        cls.done = run("search", ROBUSTNESS, "--law", "tsmc_prototype", "--objective",
                       "final_error", "--budget", "40", "--plant", "task_space", *SHORT_RUNS,
                       "--out", cls.out)
        assert cls.done.returncode == 0, cls.done.stderr

    @unittest.skipIf(SANITIZED, "a statistical claim about 5 s runs; its code paths are the "
                     "other tests' (a study, a search), so it runs in the optimised suite alone")
    def test_the_search_beats_five_times_as_many_random_trials(self):
        random = self.path("random.h5")
        done = run("study", ROBUSTNESS, "--plant", "task_space", "--controllers",
                   "tsmc_prototype", "--trials", "200", "--timeseries", "0", "--out", random,
                   "--quiet")
        self.assertEqual(done.returncode, 0, done.stderr)
        searched = final_error(self.out)
        self.assertEqual(searched.size, 40)
        self.assertGreaterEqual(searched.max(), final_error(random).max())
        # The printed worst is the file's.
        value = float(re.search(r"final_error = (\S+) m", worst_line(self.done.stdout)).group(1))
        self.assertAlmostEqual(value, searched.max(), delta=1e-6 * searched.max())

    def test_every_evaluation_is_an_ordinary_trial_with_common_noise(self):
        with h5py.File(self.out, "r") as f:
            self.assertEqual(list(f["trials/id"][:]), list(range(40)))
            self.assertEqual(len(set(f["trials/seed"][:])), 1)
            params = {name: f["trials/params"][name][:] for name in f["trials/params"]}
        self.assertEqual(sorted(params), ["friction_coeff", "leg_mass_scale", "noise_std_scale",
                                          "payload_mass"])
        # Inside the box, and its corners visited (the optimiser starts there).
        box = {"friction_coeff": (500, 1500), "payload_mass": (0, 300),
               "noise_std_scale": (0.5, 3.0), "leg_mass_scale": (0.7, 1.3)}
        for name, (low, high) in box.items():
            self.assertTrue(((params[name] >= low) & (params[name] <= high)).all(), name)
            self.assertIn(high, params[name])
            self.assertIn(low, params[name])
        info = run("info", self.out)
        self.assertEqual(info.returncode, 0, info.stderr)
        self.assertIn("trials: 40 of 40 (complete)", info.stdout)
        # Trial 0's seed: the noise a simulate of the study's trial 0 has.
        one = self.path("trial0.h5")
        done = run("simulate", "--study", ROBUSTNESS, "--controller", "tsmc_prototype",
                   "--plant", "task_space", "--duration", "0.01", "--out", one)
        self.assertEqual(done.returncode, 0, done.stderr)
        with h5py.File(one, "r") as a, h5py.File(self.out, "r") as b:
            self.assertEqual(a["trials/seed"][0], b["trials/seed"][0])

    def test_the_file_records_the_search_and_study_resume_refuses_it(self):
        with h5py.File(self.out, "r") as f:
            config = f.attrs["config"]
        # The 16 corners, then generations of 8 (the swarm's size for 4 dimensions).
        self.assertIn("[search]\nbatches = [ 16, 8, 8, 8 ]\nbudget = 40\nmethod = 'optimizer'\n"
                      "noise_seeds = 10\nobjective = 'final_error'\nobjective_kind = 'metric'\n",
                      config)
        self.assertNotIn("verify", config)
        done = run("study", ROBUSTNESS, "--plant", "task_space", "--controllers",
                   "tsmc_prototype", "--resume", "--out", self.out)
        self.assertEqual(done.returncode, 2, done.stderr)
        self.assertIn("search", done.stderr)

    def test_the_printed_command_replays_the_worst(self):
        words = replay_words(self.done.stdout)
        self.assertEqual(words[:2], ["stewartlab", "simulate"])
        replay = self.path("worst.h5")
        words[-1] = replay
        done = run(*words[1:])
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertEqual(final_error(replay)[0], final_error(self.out).max())

    def test_the_file_does_not_depend_on_the_thread_count(self):
        files = []
        for threads in ("1", "2"):
            out = self.path(f"threads{threads}.h5")
            done = run("search", ROBUSTNESS, "--law", "tsmc_prototype", "--objective", "itse",
                       "--budget", "24", "--plant", "task_space", "--set", "run.duration=0.3",
                       "--threads", threads, "--out", out, "--quiet")
            self.assertEqual(done.returncode, 0, done.stderr)
            files.append(out)
        with h5py.File(files[0], "r") as a, h5py.File(files[1], "r") as b:
            for name in ("trials/params/friction_coeff", "trials/params/payload_mass",
                         "runs/tsmc_prototype/itse"):
                self.assertTrue(np.array_equal(a[name][:], b[name][:]), name)
            self.assertEqual(a["trials/id"].shape[0], 24)

    def test_corners_and_sobol(self):
        out = self.path("corners.h5")
        done = run("search", ROBUSTNESS, "--law", "tsmc_prototype", "--objective", "peak_force",
                   "--budget", "100", "--method", "corners", "--plant", "task_space",
                   "--set", "run.duration=0.05", "--out", out, "--quiet")
        self.assertEqual(done.returncode, 0, done.stderr)
        with h5py.File(out, "r") as f:
            self.assertEqual(f["trials/id"].shape[0], 16)  # 2^4 corners, fewer than the budget
            masses = f["trials/params/payload_mass"][:]
        self.assertEqual(sorted(set(masses)), [0.0, 300.0])
        self.assertIn("16 evaluation(s) of a budget of 100", done.stdout)

    def test_the_optimizer_spends_a_small_budget(self):
        # Budgets too small for a swarm of 3 after its Sobol start (budget / 4 points) are Sobol
        # points alone; 8 to 11 gave a start of 2 and a swarm of 2, which crashed in pagmo.
        for budget, batches in ((1, "[ 1 ]"), (4, "[ 4 ]"), (8, "[ 8 ]"), (11, "[ 11 ]"),
                                (12, "[ 3, 3, 3, 3 ]")):
            out = self.path(f"small-{budget}.h5")
            done = run("search", ROBUSTNESS, "--law", "tsmc_prototype", "--objective",
                       "final_error", "--budget", str(budget), "--plant", "task_space",
                       "--set", "run.duration=0.05", "--set", "run.final_window=0.01",
                       "--noise-seeds", "1", "--out", out, "--quiet")
            self.assertEqual(done.returncode, 0, done.stderr)
            self.assertIn(f"{budget} evaluation(s) of a budget of {budget}", done.stdout)
            with h5py.File(out, "r") as f:
                self.assertIn(f"batches = {batches}", f.attrs["config"])

    def test_a_requirements_margin_is_minimised(self):
        out = self.path("requirement.h5")
        study = os.path.join(SOURCE, "studies", "robustness-requirements.toml")
        done = run("search", study, "--law", "tsmc_prototype", "--objective", "requirement",
                   "force", "--budget", "6", "--method", "sobol", "--plant", "task_space",
                   "--noise-seeds", "0", "--out", out, "--quiet")
        self.assertEqual(done.returncode, 0, done.stderr)
        with h5py.File(out, "r") as f:
            names = [str(n) for n in f["runs/tsmc_prototype/requirement_margin"].attrs["columns"]]
            margins = f["runs/tsmc_prototype/requirement_margin"][:, names.index("force")]
        value = float(re.search(r"force = (\S+) N", worst_line(done.stdout)).group(1))
        self.assertAlmostEqual(value, margins.min(), delta=1e-5 * abs(margins.min()))
        self.assertIn("margins there: final_error", done.stdout)

    def test_the_noise_seeds_are_the_studys_trials_at_the_worst_point(self):
        # The default, 10 seeds: the range holds the value the search found (seed 0's).
        value = float(re.search(r"final_error = (\S+) m", worst_line(self.done.stdout)).group(1))
        line = noise_line(self.done.stdout)
        self.assertIn("over 10 seed(s)", line)
        low, _, high = noise_range(line)
        self.assertLessEqual(low, value)
        self.assertGreaterEqual(high, value)
        self.assertLess(low, high)  # the noise matters at this point
        # Independently: a study of 3 trials at the worst point (the replay's --set options
        # fix every draw) runs it on trials 0..2's seeds.
        out = self.path("seeds.h5")
        done = run("search", ROBUSTNESS, "--law", "tsmc_prototype", "--objective",
                   "final_error", "--budget", "4", "--method", "sobol", "--plant", "task_space",
                   "--set", "run.duration=0.3", "--set", "run.final_window=0.1",
                   "--noise-seeds", "3", "--out", out, "--quiet")
        self.assertEqual(done.returncode, 0, done.stderr)
        fixing = replay_words(done.stdout)
        sets = [w for k, w in enumerate(fixing) if k > 0 and fixing[k - 1] == "--set"]
        study = self.path("at-worst.h5")
        args = ["study", ROBUSTNESS, "--controllers", "tsmc_prototype", "--plant", "task_space",
                "--trials", "3", "--timeseries", "0", "--out", study, "--quiet"]
        for word in sets:
            args += ["--set", word]
        ran = run(*args)
        self.assertEqual(ran.returncode, 0, ran.stderr)
        errors = np.sort(final_error(study))
        expected = (errors[0], errors[1], errors[2])
        for got, want in zip(noise_range(noise_line(done.stdout)), expected):
            self.assertAlmostEqual(got, want, delta=1e-5 * want)
        # K = 0: no re-runs.
        none = run("search", ROBUSTNESS, "--law", "tsmc_prototype", "--objective",
                   "final_error", "--budget", "2", "--method", "sobol", "--plant", "task_space",
                   "--set", "run.duration=0.1", "--noise-seeds", "0", "--out",
                   self.path("none.h5"), "--quiet")
        self.assertEqual(none.returncode, 0, none.stderr)
        self.assertNotIn("noise seeds", none.stdout)

    def test_verify_simbody_is_the_replay_on_the_closed_chain(self):
        out = self.path("verify.h5")
        done = run("search", ROBUSTNESS, "--law", "tsmc_prototype", "--objective",
                   "final_error", "--budget", "2", "--method", "sobol", "--plant", "task_space",
                   "--set", "run.duration=0.3", "--set", "run.final_window=0.1",
                   "--noise-seeds", "0", "--verify", "simbody", "--out", out, "--quiet")
        self.assertEqual(done.returncode, 0, done.stderr)
        line = next(l for l in done.stdout.splitlines() if l.startswith("verify: "))
        found = re.match(r"verify: final_error on simbody (\S+) m, on task_space \(the "
                         r"search's\) (\S+) m$", line)
        self.assertTrue(found, line)
        on_simbody, on_search = float(found.group(1)), float(found.group(2))
        self.assertAlmostEqual(on_search, final_error(out).max(), delta=1e-5 * on_search)
        # The printed replay with --plant simbody gives the same number.
        words = replay_words(done.stdout)
        words[words.index("--plant") + 1] = "simbody"
        words[-1] = self.path("worst-simbody.h5")
        replayed = run(*words[1:])
        self.assertEqual(replayed.returncode, 0, replayed.stderr)
        self.assertAlmostEqual(on_simbody, final_error(words[-1])[0], delta=1e-5 * on_simbody)
        # Another plant indeed (at full precision: the two agree to about 1e-6 m).
        self.assertNotEqual(final_error(words[-1])[0], final_error(out).max())
        with h5py.File(out, "r") as f:
            self.assertIn("verify = 'simbody'", f.attrs["config"])

    def test_a_requirement_named_like_a_metric_is_read_as_the_file_records(self):
        # robustness-requirements.toml has a requirement named final_error, like the metric.
        study = os.path.join(SOURCE, "studies", "robustness-requirements.toml")
        read = {}
        for words in (["final_error"], ["requirement", "final_error"]):
            out = self.path("-".join(words) + ".h5")
            done = run("search", study, "--law", "tsmc_prototype", "--objective", *words,
                       "--budget", "1", "--method", "sobol", "--plant", "task_space",
                       "--noise-seeds", "0", "--out", out, "--quiet")
            self.assertEqual(done.returncode, 0, done.stderr)
            read[words[0]] = ss.read(sr.open(out))
        metric, margin = read["final_error"], read["requirement"]
        self.assertFalse(metric.requirement)
        self.assertTrue(margin.requirement)
        self.assertEqual((metric.units, margin.units), ("m", "m"))
        self.assertTrue(np.array_equal(metric.values, final_error(self.path("final_error.h5"))))
        with h5py.File(self.path("requirement-final_error.h5"), "r") as f:
            g = f["runs/tsmc_prototype/requirement_margin"]
            column = [str(n) for n in g.attrs["columns"]].index("final_error")
            self.assertTrue(np.array_equal(margin.values, g[:, column]))
        self.assertEqual(metric.batches, (1,))

    def test_the_reader_gives_each_batchs_start_and_refuses_a_file_without_the_record(self):
        s = ss.read(sr.open(self.out))
        self.assertEqual(s.batches, (16, 8, 8, 8))
        self.assertEqual(list(s.batch_starts()), [0, 16, 24, 32])
        # A file as the search wrote it before objective_kind and batches: refused, saying so.
        old = self.path("old.h5")
        shutil.copy(self.out, old)
        with h5py.File(old, "r+") as f:
            config = f.attrs["config"]
            f.attrs["config"] = re.sub(r"(batches|objective_kind) = [^\n]*\n", "", config)
            reseal(f)
        with self.assertRaisesRegex(sr.InputError, "lacks objective_kind and batches"):
            ss.read(sr.open(old))

    def test_bad_input_is_exit_2(self):
        def child(name, uncertainty):
            path = self.path(name + ".toml")
            with open(path, "w") as stream:
                stream.write(f'extends = "{ROBUSTNESS}"\nname = "{name}"\n[uncertainty]\n'
                             + uncertainty + "\n")
            return path
        normal = child("normal", 'payload_mass = { dist = "normal", mean = 100, std = 10 }')
        per_leg = child("per_leg", 'friction_coeff = { dist = "uniform", low = 500, high = 1500, '
                        'shared = false }')
        common = ["--law", "tsmc_prototype", "--plant", "task_space"]
        cases = [
            ([ROBUSTNESS, "--budget", "4", "--objective", "overshoot"], "unknown objective"),
            ([ROBUSTNESS, "--budget", "4", "--objective", "requirement", "tracking"],
             "no such requirement"),
            ([ROBUSTNESS, "--budget", "4", "--objective", "itse", "--method", "grid"],
             "--method 'grid'"),
            ([ROBUSTNESS, "--budget", "0", "--objective", "itse"], "--budget"),
            ([normal, "--budget", "4", "--objective", "itse"], "key 'uncertainty.payload_mass'"),
            ([per_leg, "--budget", "4", "--objective", "itse"], "shared = true"),
            ([ROBUSTNESS, "--budget", "4", "--objective", "itse", "--noise-seeds", "-1"],
             "--noise-seeds -1"),
            ([ROBUSTNESS, "--budget", "4", "--objective", "itse", "--verify", "rigid"],
             "--verify 'rigid'"),
        ]
        for k, (args, words) in enumerate(cases):
            with self.subTest(words=words):
                out = self.path(f"bad{k}.h5")
                done = run("search", *args, *common, "--out", out)
                self.assertEqual(done.returncode, 2, done.stderr)
                self.assertIn(words, done.stderr)
                self.assertFalse(os.path.exists(out))
