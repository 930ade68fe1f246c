"""Studies split into shards (study --shard I/N) and joined again (stewartlab merge): the merged
file is the single-process file dataset for dataset (wall times aside); merge refuses shards of
other configurations, overlapping, missing or incomplete ones (exit 2, naming the file or the
shard); a shard's file resumes with its own --shard only.

Run by ctest with STEWARTLAB_CLI and STEWARTLAB_SOURCE_DIR set.
"""
import os
import random
import shutil
import signal
import subprocess
import time
import unittest

import h5py
import numpy as np

from results_support import CLI, PLATE_STUDY, TempDirTest, differences, run

TRIALS = 12  # the plate study's
MANY_TRIALS = 4000  # of 0.01 s: a merge that takes a while to stop part way


def study(out, *extra):
    return run("study", PLATE_STUDY, "--out", out, *extra)


def truncate_to(path, trials):
    """A shard's file cut short: as a stop leaves it (fewer whole trials than planned)."""
    with h5py.File(path, "r+") as f:
        f["trials/id"].resize(trials, axis=0)


class ShardTest(TempDirTest):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.whole = cls.path("whole.h5")
        result = study(cls.whole, "--threads", "1")
        assert result.returncode == 0, result.stderr
        cls.halves = []
        for i in (1, 2):
            out = cls.path(f"half{i}.h5")
            result = study(out, "--shard", f"{i}/2", "--threads", "2")
            assert result.returncode == 0, result.stderr
            cls.halves.append(out)

    def test_a_shard_file_holds_its_interleaved_trials_and_records_the_shard(self):
        with h5py.File(self.halves[1], "r") as f:
            np.testing.assert_array_equal(f["trials/id"][:], np.arange(1, TRIALS, 2))
            self.assertEqual(f.attrs["shard_index"], 2)
            self.assertEqual(f.attrs["shard_count"], 2)
            self.assertEqual(f.attrs["trials_planned"], TRIALS // 2)
            # Signals of trials 0..4 are kept: shard 2/2 holds 1 and 3 of them.
            np.testing.assert_array_equal(f["timeseries/trial_id"][:], [1, 3])
        info = run("info", self.halves[1])
        self.assertEqual(info.returncode, 0, info.stderr)
        self.assertIn("trials: 6 of 6 (complete)", info.stdout)

    def test_merged_halves_are_the_single_process_file(self):
        merged = self.path("merged2.h5")
        result = run("merge", merged, self.halves[1], self.halves[0])
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn(f"merged {TRIALS} trials of 2 shards", result.stdout)
        self.assertEqual(differences(self.whole, merged), [])
        with h5py.File(merged, "r") as f:
            self.assertNotIn("shard_count", f.attrs)

    def test_merged_thirds_in_any_order_are_the_single_process_file(self):
        thirds = []
        for i in (1, 2, 3):
            out = self.path(f"third{i}.h5")
            result = study(out, "--shard", f"{i}/3")
            self.assertEqual(result.returncode, 0, result.stderr)
            thirds.append(out)
        random.Random(3).shuffle(thirds)
        merged = self.path("merged3.h5")
        result = run("merge", merged, *thirds)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(differences(self.whole, merged), [])

    def refused(self, *shards):
        result = run("merge", self.path("refused.h5"), *shards)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertFalse(os.path.exists(self.path("refused.h5")))
        return result.stderr

    def test_merge_refuses_a_missing_shard(self):
        self.assertIn("shard 2/2 is missing", self.refused(self.halves[0]))

    def test_merge_refuses_overlapping_shards(self):
        copy = self.path("half1-copy.h5")
        shutil.copy(self.halves[0], copy)
        err = self.refused(self.halves[0], copy, self.halves[1])
        self.assertIn("both shard 1/2", err)

    def test_merge_refuses_shards_of_another_configuration(self):
        other = self.path("other-seed.h5")
        self.assertEqual(study(other, "--shard", "2/2", "--seed", "12").returncode, 0)
        err = self.refused(self.halves[0], other)
        self.assertIn(other, err)
        self.assertIn("study.seed", err)

    def test_merge_refuses_an_incomplete_shard_and_resume_completes_it(self):
        cut = self.path("cut.h5")
        self.assertEqual(study(cut, "--shard", "2/2").returncode, 0)
        truncate_to(cut, 2)
        err = self.refused(self.halves[0], cut)
        self.assertIn(cut, err)
        self.assertIn("incomplete", err)
        # Resuming with another shard is refused; with its own it completes.
        wrong = study(cut, "--shard", "1/2", "--resume")
        self.assertEqual(wrong.returncode, 2, wrong.stderr)
        self.assertIn("--shard 2/2", wrong.stderr)
        self.assertEqual(study(cut, "--resume").returncode, 2)
        resumed = study(cut, "--shard", "2/2", "--resume")
        self.assertEqual(resumed.returncode, 0, resumed.stderr)
        merged = self.path("merged-resumed.h5")
        self.assertEqual(run("merge", merged, self.halves[0], cut).returncode, 0)
        self.assertEqual(differences(self.whole, merged), [])

    def test_an_existing_output_is_refused_without_pointing_at_resume(self):
        merged = self.path("merged-twice.h5")
        self.assertEqual(run("merge", merged, *self.halves).returncode, 0)
        again = run("merge", merged, *self.halves)
        self.assertEqual(again.returncode, 2, again.stderr)
        self.assertIn("pass --overwrite", again.stderr)
        self.assertNotIn("--resume", again.stderr)

    def test_a_signal_stops_merge_removing_the_partial_file(self):
        # Shards of many short trials, so that copying them takes a while.
        big = [self.path(f"big{i}.h5") for i in (1, 2)]
        for i, out in enumerate(big, 1):
            result = study(out, "--shard", f"{i}/2", "--trials", str(MANY_TRIALS),
                           "--timeseries", "0", "--set", "run.duration=0.01", "--quiet")
            self.assertEqual(result.returncode, 0, result.stderr)
        out = self.path("stopped.h5")
        for sig in (signal.SIGTERM, signal.SIGINT):
            with self.subTest(signal=sig.name):
                proc = subprocess.Popen([CLI, "merge", out, *big], stdout=subprocess.DEVNULL,
                                        stderr=subprocess.PIPE, text=True)
                while not os.path.exists(out) and proc.poll() is None:
                    time.sleep(0.005)
                proc.send_signal(sig)
                _, err = proc.communicate(timeout=60)
                self.assertEqual(proc.returncode, 130, err)
                self.assertIn(f"stopped: removed the partial {out}", err)
                for leftover in ("", ".journal", ".lock", ".tmp", ".journal.tmp"):
                    self.assertFalse(os.path.exists(out + leftover), leftover)

    def test_merge_refuses_a_file_that_is_no_shard(self):
        self.assertIn("not a shard", self.refused(self.whole, self.halves[1]))

    def test_bad_shard_option_and_merge_help(self):
        for bad in ("0/2", "3/2", "1/0", "a/b", "1", "1/2/3"):
            result = study(self.path("bad.h5"), "--shard", bad)
            self.assertEqual(result.returncode, 2, bad)
            self.assertIn("--shard", result.stderr)
        result = run("merge", "--help")
        self.assertEqual(result.returncode, 0)
        self.assertIn("merge OUT.h5 SHARD.h5", result.stdout)


if __name__ == "__main__":
    unittest.main()
