"""What a study keeps when it is killed (kill -9 at random instants, then --resume), when two
writers meet on one file, when a reader opens a running study, and when the disk fills up.

Run by ctest with STEWARTLAB_CLI and STEWARTLAB_SOURCE_DIR set."""
import os
import random
import signal
import subprocess
import tempfile
import time
import unittest

import numpy as np

from results_support import CLI, PLATE_STUDY, differences, open_results, run

KILLS = 30


def start(out, *extra):
    err = open(out + ".stderr", "w")
    # --log-trials: one "[done/total] trial ..." line per trial written, the record of which
    # trials finished before a kill.
    proc = subprocess.Popen([CLI, "study", PLATE_STUDY, "--out", out, "--log-trials", *extra],
                            stdout=subprocess.DEVNULL, stderr=err)
    proc.err_file = err
    return proc


def reported_trials(out):
    with open(out + ".stderr") as stream:
        return sum(1 for line in stream if line.startswith("["))


class KillTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.reference = os.path.join(cls.tmp.name, "reference.h5")
        began = time.monotonic()
        done = run("study", PLATE_STUDY, "--out", cls.reference)
        cls.wall = time.monotonic() - began
        assert done.returncode == 0, done.stderr

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_kill_9_at_random_instants_then_resume_equals_an_uninterrupted_run(self):
        rng = random.Random(20261215)
        killed_with_trials = 0
        torn = 0  # kills that tore an HDF5 metadata flush: resume refuses the file, clearly
        for k in range(KILLS):
            out = os.path.join(self.tmp.name, f"killed{k}.h5")
            proc = start(out)
            time.sleep(rng.uniform(0.0, self.wall))
            proc.send_signal(signal.SIGKILL)
            proc.wait()
            proc.err_file.close()
            finished = reported_trials(out)
            if os.path.exists(out):
                # Every trial reported finished is readable before any repair.
                with open_results(out) as f:
                    self.assertGreaterEqual(f["trials/id"].shape[0], finished, f"kill {k}")
                killed_with_trials += finished > 0
                again = run("study", PLATE_STUDY, "--out", out, "--resume")
            else:  # killed before its header was in
                self.assertEqual(finished, 0)
                again = run("study", PLATE_STUDY, "--out", out)
            if again.returncode == 2 and "metadata checksum" in again.stderr:
                # A known gap (README, results file): SWMR orders its writes for live readers, and
                # a kill inside one of its metadata flushes can leave a block torn. Resume then
                # refuses the file as damaged (exit 2, never a wrong file); the finished trials
                # were readable above.
                torn += 1
                continue
            self.assertEqual(again.returncode, 0, f"kill {k}: {again.stderr}")
            self.assertEqual(differences(out, self.reference), [], f"kill {k}")
            self.assertFalse(os.path.exists(out + ".tmp"), f"kill {k}")
            self.assertFalse(os.path.exists(out + ".lock"), f"kill {k}")
        self.assertGreater(killed_with_trials, 0, "no kill landed after a finished trial")
        self.assertLessEqual(torn, KILLS // 10, "more torn files than the rare flush window gives")


class WritersAndReadersTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.out = os.path.join(self.tmp.name, "busy.h5")

    def tearDown(self):
        self.tmp.cleanup()

    def wait_for_trials(self, proc, n):
        while reported_trials(self.out) < n:
            self.assertIsNone(proc.poll(), "the study ended too soon")
            time.sleep(0.02)

    def test_second_writer_is_refused_naming_the_first(self):
        first = start(self.out, "--threads", "1", "--trials", "400")
        try:
            self.wait_for_trials(first, 1)
            for extra in ([], ["--overwrite"], ["--resume"]):
                second = run("study", PLATE_STUDY, "--out", self.out, *extra)
                self.assertEqual(second.returncode, 2, extra)
                self.assertIn(f"process {first.pid}", second.stderr, extra)
            simulate = run("simulate", "--study", PLATE_STUDY, "--controller", "tsmc_prototype",
                           "--out", self.out, "--overwrite")
            self.assertEqual(simulate.returncode, 2)
            self.assertIn(f"process {first.pid}", simulate.stderr)
            # The first writer was not disturbed: it goes on adding trials.
            n = reported_trials(self.out)
            self.wait_for_trials(first, n + 2)
        finally:
            first.send_signal(signal.SIGINT)
            first.wait(timeout=120)
            first.err_file.close()
        self.assertEqual(first.returncode, 130)
        with open_results(self.out) as f:
            self.assertEqual(f["trials/id"].shape[0], reported_trials(self.out))

    def test_stale_lock_of_a_dead_writer_is_taken_over(self):
        with open(self.out + ".lock", "w") as stream:
            stream.write("process 999999999 on host gone\n")
        done = run("study", PLATE_STUDY, "--out", self.out, "--trials", "2")
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertFalse(os.path.exists(self.out + ".lock"))

    def test_refused_overwrite_keeps_the_old_file_and_a_stopped_one_too(self):
        self.assertEqual(run("study", PLATE_STUDY, "--out", self.out, "--trials", "2")
                         .returncode, 0)
        # An --overwrite stopped before its first trial leaves the old file as it was.
        proc = start(self.out, "--overwrite", "--trials", "3")
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        proc.err_file.close()
        with open_results(self.out) as f:
            self.assertEqual(f["trials/id"].shape[0], 2)
            self.assertEqual(int(f.attrs["trials_planned"]), 2)
        again = run("study", PLATE_STUDY, "--out", self.out, "--trials", "3", "--overwrite")
        self.assertEqual(again.returncode, 0, again.stderr)
        with open_results(self.out) as f:
            self.assertEqual(f["trials/id"].shape[0], 3)

    def test_reader_opens_a_running_study(self):
        proc = start(self.out, "--threads", "1", "--trials", "400")
        try:
            self.wait_for_trials(proc, 2)
            for _ in range(3):
                info = run("info", self.out)
                self.assertEqual(info.returncode, 0, info.stderr)
                self.assertIn("incomplete", info.stdout)
                with open_results(self.out) as f:
                    n = f["trials/id"].shape[0]
                    self.assertGreaterEqual(n, 2)
                    np.testing.assert_array_equal(f["trials/id"][:n], np.arange(n))
                    for c in ("tsmc_prototype", "computed_torque"):
                        self.assertGreaterEqual(f["runs"][c]["itse"].shape[0], n)
                        self.assertTrue(np.all(np.isfinite(f["runs"][c]["itse"][:n])))
                time.sleep(0.1)
        finally:
            proc.send_signal(signal.SIGINT)
            proc.wait(timeout=120)
            proc.err_file.close()


class FullDiskTest(unittest.TestCase):
    """A study on a tmpfs too small for it: a message naming the file and the system's reason,
    exit 1, and the trials before it readable (and resumable elsewhere)."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.mount = os.path.join(self.tmp.name, "small")
        os.mkdir(self.mount)
        if os.geteuid() != 0:
            self.skipTest("mounting a small tmpfs needs root (this test runs as a user)")
        mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=600k", "tmpfs",
                                  self.mount], capture_output=True, text=True)
        if mounted.returncode != 0:
            self.skipTest(f"cannot mount a tmpfs here: {mounted.stderr.strip()}")

    def tearDown(self):
        subprocess.run(["umount", self.mount], capture_output=True)
        self.tmp.cleanup()

    def test_full_disk_is_an_error_and_keeps_the_finished_trials(self):
        out = os.path.join(self.mount, "full.h5")
        done = run("study", PLATE_STUDY, "--out", out, "--trials", "200", "--timeseries", "-1",
                   "--log-trials")
        self.assertEqual(done.returncode, 1, done.stderr)
        self.assertIn(out, done.stderr)
        self.assertIn("No space left on device", done.stderr)
        finished = sum(1 for line in done.stderr.splitlines() if line.startswith("["))
        self.assertGreater(finished, 0, done.stderr)
        with open_results(out) as f:
            self.assertGreaterEqual(f["trials/id"].shape[0], finished)
        info = run("info", out)
        self.assertEqual(info.returncode, 0, info.stderr)


if __name__ == "__main__":
    unittest.main()
