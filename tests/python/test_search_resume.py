"""`stewartlab search --resume`: a search killed (kill -9) part way, in its first batch or in the
swarm's, then resumed, leaves the file an uninterrupted search writes (every dataset and
attribute but the wall times and the creation time) and prints the same worst; a complete file
resumed runs nothing and prints it again; a resume with another --budget or --objective, or of
a file whose draws are not the search's, is exit 2 naming what differs and leaves the file's
bytes as they were, with no journal or temporary file beside it.

Run by ctest with STEWARTLAB_CLI and STEWARTLAB_SOURCE_DIR set."""
import os
import shutil
import subprocess
import time
import unittest

import h5py

from results_support import CLI, SANITIZED, SOURCE, TempDirTest, differences, run, trials_in

ROBUSTNESS = os.path.join(SOURCE, "studies", "robustness.toml")
# 16 corners, then two generations of 8 (the swarm's size for the box's 4 dimensions). The
# runs are short (the test is of the file), long enough that a kill lands inside a batch.
SEARCH = ["search", ROBUSTNESS, "--law", "tsmc_prototype", "--objective", "final_error",
          "--budget", "32", "--plant", "task_space", "--noise-seeds", "2",
          "--set", f"run.duration={0.5 if SANITIZED else 3.0}", "--set", "run.final_window=0.1"]


def outcome(done, out):
    """What the search printed (with --quiet: the worst, its point, the replay, the noise
    seeds' range), its file's name taken out."""
    return done.stdout.replace(out, "OUT")


def contents(path):
    with open(path, "rb") as f:
        return f.read()


def killed_search(out, trials):
    """The search on one thread, killed (SIGKILL) once `trials` of its evaluations are in the
    file; returns how many were (the kill may land while a batch is being appended)."""
    proc = subprocess.Popen([CLI, *SEARCH, "--threads", "1", "--out", out, "--quiet"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        while trials_in(out) < trials and proc.poll() is None:
            time.sleep(0.01)
        proc.kill()
    finally:
        proc.wait()
    return trials_in(out)


class SearchResumeTest(TempDirTest):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.whole = cls.path("whole.h5")
        cls.done = run(*SEARCH, "--out", cls.whole, "--quiet")
        assert cls.done.returncode == 0, cls.done.stderr

    def test_a_killed_search_resumed_is_the_uninterrupted_one(self):
        # In the corners' batch (as soon as one is in), and in the swarm's first generation.
        for name, trials in (("in-start.h5", 1), ("in-swarm.h5", 17)):
            out = self.path(name)
            held = killed_search(out, trials)
            self.assertTrue(trials <= held < 32, f"{name}: {held} trials when killed")
            done = run(*SEARCH, "--resume", "--threads", "2", "--out", out, "--quiet")
            self.assertEqual(done.returncode, 0, done.stderr)
            self.assertEqual(differences(out, self.whole), [], name)
            self.assertFalse(os.path.exists(out + ".journal"), name)
            self.assertEqual(outcome(done, out), outcome(self.done, self.whole), name)
            self.assertIn(f"wrote {out} (32 evaluations)", done.stderr)

    def test_a_complete_file_resumed_runs_nothing_and_prints_the_worst(self):
        out = self.path("complete.h5")
        shutil.copy(self.whole, out)
        done = run(*SEARCH, "--resume", "--out", out, "--quiet")
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertEqual(outcome(done, out), outcome(self.done, self.whole))
        self.assertEqual(differences(out, self.whole), [])
        with h5py.File(out, "r") as a, h5py.File(self.whole, "r") as b:
            # The recorded wall times: no trial ran again.
            name = "runs/tsmc_prototype/wall_time"
            self.assertEqual(list(a[name][:]), list(b[name][:]))

    def test_another_search_is_refused_naming_what_differs(self):
        out = self.path("other.h5")
        shutil.copy(self.whole, out)
        copied = contents(out)
        for option, value, key in (("--budget", "40", "search.budget"),
                                   ("--objective", "itse", "search.objective")):
            words = list(SEARCH)
            words[words.index(option) + 1] = value
            done = run(*words, "--resume", "--out", out, "--quiet")
            self.assertEqual(done.returncode, 2, done.stderr)
            self.assertIn(key, done.stderr)
            self.assert_left_as_it_was(out, copied)
        # The same configuration, other draws from trial 5 on: another search's file, which the
        # refusal leaves as it was, with nothing beside it.
        with h5py.File(out, "r+") as f:
            f["trials/params/payload_mass"][5] += 1.0
        edited = contents(out)
        done = run(*SEARCH, "--resume", "--out", out, "--quiet")
        self.assertEqual(done.returncode, 2, done.stderr)
        self.assertIn("trial 5 holds payload_mass", done.stderr)
        self.assertIn("another search", done.stderr)
        self.assert_left_as_it_was(out, edited)

    def assert_left_as_it_was(self, out, before):
        """A refused resume leaves the file's bytes, and nothing beside it."""
        self.assertTrue(contents(out) == before, f"{out} was rewritten")
        for beside in (".journal", ".tmp", ".journal.tmp", ".lock"):
            self.assertFalse(os.path.exists(out + beside), out + beside)

    def test_resume_and_overwrite_exclude_each_other(self):
        done = run(*SEARCH, "--resume", "--overwrite", "--out", self.path("both.h5"))
        self.assertEqual(done.returncode, 2, done.stderr)
        self.assertIn("--resume and --overwrite", done.stderr)
        done = run(*SEARCH, "--resume", "--out", self.path("missing.h5"))
        self.assertEqual(done.returncode, 2, done.stderr)
        self.assertIn("nothing to resume", done.stderr)


if __name__ == "__main__":
    unittest.main()
