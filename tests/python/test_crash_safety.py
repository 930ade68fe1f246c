"""What a study keeps when it is killed (kill -9 at random instants, then --resume), when two
writers meet on one file, when a reader opens a running study, and when the disk fills up.

Run by ctest with STEWARTLAB_CLI and STEWARTLAB_SOURCE_DIR set."""
import concurrent.futures
import os
import random
import signal
import struct
import subprocess
import tempfile
import time
import unittest
import zlib

import numpy as np

from results_support import CLI, PLATE_STUDY, SANITIZED, differences, open_results, run

# Under the sanitizers each kill costs several times as much; four still put two kills after a
# finished trial (the odd ones count from it).
KILLS = 4 if SANITIZED else 30


def start(out, *extra):
    err = open(out + ".stderr", "w")
    # --log-trials: one "[done/total] trial ..." line per trial written, the record of which
    # trials finished before a kill.
    proc = subprocess.Popen([CLI, "study", PLATE_STUDY, "--out", out, "--log-trials", *extra],
                            stdout=subprocess.DEVNULL, stderr=err)
    proc.err_file = err
    return proc


def journal_records(path):
    """The payloads of a journal's records (docs/reference/results-format.md), header first."""
    with open(path, "rb") as stream:
        data = stream.read()
    records, at = [], 0
    while at + 8 <= len(data):
        length, _ = struct.unpack_from("<II", data, at)
        records.append(data[at + 8:at + 8 + length])
        at += 8 + length
    return records


def flip_text(path, old, new):
    """Replaces the one occurrence of `old` in the file's bytes (an attribute's text in its
    heap) by `new`, of the same length: the damage of a flipped bit or byte."""
    with open(path, "r+b") as stream:
        data = stream.read()
        assert data.count(old) == 1 and len(old) == len(new), (path, old, data.count(old))
        stream.seek(data.index(old))
        stream.write(new)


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
        instants = [rng.uniform(0.0, self.wall) for _ in range(KILLS)]

        def kill_then_resume(k):
            """Kill k: what it found (the failures as messages, for the test's thread). Every
            other kill's instant counts from the first trial reported, so that some kills land
            after a finished trial however slow the start-up is beside the other tests."""
            out = os.path.join(self.tmp.name, f"killed{k}.h5")
            proc = start(out)
            if k % 2:
                while reported_trials(out) == 0 and proc.poll() is None:
                    time.sleep(0.002)
                time.sleep(instants[k] / 2)
            else:
                time.sleep(instants[k])
            proc.send_signal(signal.SIGKILL)
            proc.wait()
            proc.err_file.close()
            finished = reported_trials(out)
            failures = []
            if os.path.exists(out):
                # Every trial reported finished is readable before any repair.
                with open_results(out) as f:
                    if f["trials/id"].shape[0] < finished:
                        failures.append(f"{f['trials/id'].shape[0]} trials, {finished} reported")
                again = run("study", PLATE_STUDY, "--out", out, "--resume")
            else:  # killed before its header was in
                if finished != 0:
                    failures.append(f"no file, {finished} trials reported")
                again = run("study", PLATE_STUDY, "--out", out)
            # Also a kill inside one of HDF5's metadata flushes, which can tear a block of the
            # file: --resume then rebuilds it from its journal of finished trials.
            if again.returncode != 0:
                failures.append(f"exit {again.returncode}: {again.stderr}")
            else:
                failures += differences(out, self.reference)
            failures += [f"{left} left" for left in (".tmp", ".lock", ".journal", ".journal.tmp")
                         if os.path.exists(out + left)]
            return failures, finished

        # Two kills at a time: each mostly waits (its instant, the processes' start-up).
        with concurrent.futures.ThreadPoolExecutor(2) as pool:
            outcomes = list(pool.map(kill_then_resume, range(KILLS)))
        for k, (failures, _) in enumerate(outcomes):
            self.assertEqual(failures, [], f"kill {k}")
        self.assertGreater(sum(finished > 0 for _, finished in outcomes), 0,
                           "no kill landed after a finished trial")


class JournalTest(unittest.TestCase):
    """A results file damaged after its study stopped (a torn superblock, a truncation, a
    deletion) is rebuilt from its journal by --resume, equal to an uninterrupted run."""
    # Enough that a study is still running when its third trial is reported (a sanitized trial
    # takes several times as long).
    TRIALS = "12" if SANITIZED else "40"

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.reference = os.path.join(cls.tmp.name, "reference.h5")
        done = run("study", PLATE_STUDY, "--out", cls.reference, "--trials", cls.TRIALS)
        assert done.returncode == 0, done.stderr

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def stopped_study(self, name, *extra):
        """A study stopped (SIGINT) after at least 3 finished trials: an incomplete file and
        its journal."""
        out = os.path.join(self.tmp.name, name)
        proc = start(out, "--threads", "1", "--trials", self.TRIALS, *extra)
        while reported_trials(out) < 3 and proc.poll() is None:
            time.sleep(0.005)
        proc.send_signal(signal.SIGINT)
        proc.wait(timeout=120)
        proc.err_file.close()
        if proc.returncode == 0:
            self.skipTest("the study finished before it could be stopped")
        self.assertEqual(proc.returncode, 130)
        self.assertTrue(os.path.exists(out + ".journal"))
        with open_results(out) as f:
            self.finished = f["trials/id"].shape[0]
        return out

    def assert_rebuilt(self, out, trials):
        again = run("study", PLATE_STUDY, "--out", out, "--trials", self.TRIALS, "--resume")
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertIn(f"rebuilt its {trials} finished trial(s) from {out}.journal", again.stderr)
        self.assertEqual(differences(out, self.reference), [])
        self.assertFalse(os.path.exists(out + ".journal"))
        return again

    def test_torn_metadata_is_rebuilt_from_the_journal(self):
        out = self.stopped_study("torn.h5")
        with open(out, "r+b") as stream:
            stream.seek(44)  # the superblock's checksum (version 3: its last 4 of 48 bytes)
            byte = stream.read(1)
            stream.seek(44)
            stream.write(bytes([byte[0] ^ 0xFF]))
        info = run("info", out)
        self.assertEqual(info.returncode, 2, info.stderr)
        self.assertIn(f"holds {self.finished} usable finished trial(s)", info.stderr)
        self.assertIn("--resume` (the same study) will rebuild the file from them", info.stderr)
        self.assert_rebuilt(out, self.finished)

    def test_truncated_file_is_rebuilt_from_the_journal(self):
        out = self.stopped_study("truncated.h5")
        os.truncate(out, os.path.getsize(out) * 2 // 3)
        self.assert_rebuilt(out, self.finished)

    def test_missing_file_is_rebuilt_from_the_journal(self):
        out = self.stopped_study("missing.h5")
        os.remove(out)
        # A new study would lose the journalled trials: refused.
        refused = run("study", PLATE_STUDY, "--out", out, "--trials", self.TRIALS)
        self.assertEqual(refused.returncode, 2, refused.stderr)
        self.assertIn("--resume rebuilds the file from them", refused.stderr)
        self.assert_rebuilt(out, self.finished)

    def test_torn_journal_tail_is_ignored(self):
        out = self.stopped_study("torn_tail.h5")
        os.truncate(out + ".journal", os.path.getsize(out + ".journal") - 5)
        os.truncate(out, 1000)
        again = self.assert_rebuilt(out, self.finished - 1)
        self.assertIn("torn record", again.stderr)

    def test_journal_of_another_study_is_refused(self):
        out = self.stopped_study("other.h5", "--seed", "12")
        os.truncate(out, 1000)
        again = run("study", PLATE_STUDY, "--out", out, "--trials", self.TRIALS, "--resume")
        self.assertEqual(again.returncode, 2, again.stderr)
        self.assertIn("its journal cannot rebuild it", again.stderr)
        self.assertIn("differing keys: study.seed", again.stderr)
        self.assertTrue(os.path.exists(out + ".journal"))  # refused: nothing was changed

    def test_damaged_config_attribute_is_rebuilt_from_the_journal_as_info_says(self):
        out = self.stopped_study("config.h5")
        flip_text(out, b"friction = 1000.0", b"friction = 9000.0")
        info = run("info", out)
        self.assertEqual(info.returncode, 2, info.stderr)
        self.assertIn("attributes of / are damaged", info.stderr)
        self.assertIn(f"holds {self.finished} usable finished trial(s)", info.stderr)
        self.assert_rebuilt(out, self.finished)

    def edited_journal(self, name, edit):
        """A stopped study's file truncated (so that --resume reads its journal), its journal's
        trial records edited by `edit(records) -> records`."""
        out = self.stopped_study(name)
        os.truncate(out, 1000)
        header, *records = journal_records(out + ".journal")
        with open(out + ".journal", "wb") as stream:
            for payload in [header] + edit(records):
                stream.write(struct.pack("<II", len(payload), zlib.crc32(payload)) + payload)
        return out

    def test_repeated_and_swapped_journal_records_are_repaired_as_info_says(self):
        out = self.edited_journal("repeated.h5",
                                  lambda r: [r[1], r[0], r[0]] + r[2:] + r[-1:])
        info = run("info", out)
        self.assertIn(f"holds {self.finished} usable finished trial(s)", info.stderr)
        self.assertIn("ignored 2 repeated record(s)", info.stderr)
        again = self.assert_rebuilt(out, self.finished)
        self.assertIn("ignored 2 repeated record(s)", again.stderr)

    def test_a_missing_journal_record_rebuilds_the_trials_before_it(self):
        out = self.edited_journal("gap.h5", lambda r: r[:1] + r[2:])
        info = run("info", out)
        self.assertIn("holds 1 usable finished trial(s)", info.stderr)
        self.assertIn("trial 1 is missing", info.stderr)
        again = self.assert_rebuilt(out, 1)  # and completes: the gap is never written
        self.assertIn(f"left out the {self.finished - 2} trial(s) after it", again.stderr)

    def test_overwrite_replaces_the_journal_with_its_file(self):
        out = self.stopped_study("replaced.h5", "--seed", "12")
        done = run("study", PLATE_STUDY, "--out", out, "--trials", self.TRIALS, "--overwrite")
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertEqual(differences(out, self.reference), [])
        self.assertFalse(os.path.exists(out + ".journal"))



class ControllerCountTest(unittest.TestCase):
    """A study of many controllers (a sweep of one key) writes, reads and resumes: the writer
    used to abort with heap corruption past about 100 (HDF5's metadata cache evicting a chunk
    index under SWMR): 300, or under the sanitizers (each controller's start-up instrumented)
    110, still past it."""
    CONTROLLERS = 110 if SANITIZED else 300

    def test_a_sweep_of_many_controllers_is_written_whole(self):
        values = ",".join(str(k) for k in range(1, self.CONTROLLERS + 1))
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "many.h5")
            args = ("study", PLATE_STUDY, "--out", out, "--trials", "2", "--timeseries", "1",
                    "--set", "run.duration=0.01", "--set", f'sweep."controllers.tsmc_prototype.k1"=[{values}]')
            done = run(*args)
            self.assertEqual(done.returncode, 0, done.stderr[-2000:])
            with open_results(out) as f:
                # The sweep's variants and the study's computed_torque.
                self.assertEqual(len(f.attrs["controllers"]), self.CONTROLLERS + 1)
                self.assertEqual(f["trials/id"].shape[0], 2)
                self.assertEqual(f[f"runs/tsmc_prototype[k1={self.CONTROLLERS}]/itse"].shape,
                                 (2, 6))
            info = run("info", out)
            self.assertEqual(info.returncode, 0, info.stderr[-2000:])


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

    def test_links_to_a_file_being_written_are_refused(self):
        # A symbolic link takes its target's lock; a hard link (another name of the same file,
        # which a writer replacing one name would split from it) is refused as an output.
        first = start(self.out, "--threads", "1", "--trials", "400")
        symlink, hardlink = self.out + ".sym.h5", self.out + ".hard.h5"
        try:
            self.wait_for_trials(first, 1)
            os.symlink(os.path.basename(self.out), symlink)
            for link, reason in ((symlink, f"process {first.pid}"), (hardlink, "hard links")):
                if link == hardlink:  # after the symlink's cases, which it would refuse too
                    os.link(self.out, hardlink)
                for extra in (["--resume"], ["--overwrite"]):
                    second = run("study", PLATE_STUDY, "--out", link, "--threads", "1",
                                 "--trials", "400", *extra, timeout=60)
                    self.assertEqual(second.returncode, 2, (link, extra, second.stderr))
                    self.assertIn(reason, second.stderr)
            self.assertTrue(os.path.islink(symlink))
            self.assertEqual(os.stat(hardlink).st_ino, os.stat(self.out).st_ino)
            n = reported_trials(self.out)
            self.wait_for_trials(first, n + 2)  # the first writer goes on
        finally:
            first.send_signal(signal.SIGINT)
            first.wait(timeout=120)
            first.err_file.close()
        self.assertEqual(first.returncode, 130)

    def test_a_symlink_is_written_at_its_target(self):
        target = os.path.join(self.tmp.name, "target.h5")
        link = os.path.join(self.tmp.name, "link.h5")
        self.assertEqual(run("study", PLATE_STUDY, "--out", target, "--trials", "2").returncode,
                         0)
        os.symlink("target.h5", link)
        for extra, trials in ((["--overwrite"], "3"), (["--resume"], "4")):
            done = run("study", PLATE_STUDY, "--out", link, "--trials", trials, *extra)
            self.assertEqual(done.returncode, 0, done.stderr)
            self.assertTrue(os.path.islink(link), extra)
            with open_results(target) as f:
                self.assertEqual(f["trials/id"].shape[0], int(trials), extra)
        self.assertEqual(sorted(os.listdir(self.tmp.name)), ["link.h5", "target.h5"])

    def test_stale_lock_of_a_dead_writer_is_taken_over(self):
        with open(self.out + ".lock", "w") as stream:
            stream.write("process 999999999 on host gone\n")
        done = run("study", PLATE_STUDY, "--out", self.out, "--trials", "2")
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertFalse(os.path.exists(self.out + ".lock"))
        check = run("info", self.out, "--require-complete")  # complete: the check passes
        self.assertEqual(check.returncode, 0, check.stderr)
        self.assertEqual(check.stderr, "")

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
                # A batch script's check after the study (docs/guide/mpi-exit-codes.md).
                check = run("info", self.out, "--require-complete")
                self.assertEqual(check.returncode, 1, check.stderr)
                self.assertIn(f"{self.out} is incomplete (", check.stderr)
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


class SmallTmpfsTest(unittest.TestCase):
    """A test on a tmpfs of a chosen size (mounting one needs root)."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.mount = os.path.join(self.tmp.name, "small")
        os.mkdir(self.mount)
        if os.geteuid() != 0:
            self.skipTest("mounting a small tmpfs needs root (this test runs as a user)")

    def mount_tmpfs(self, size):
        subprocess.run(["umount", self.mount], capture_output=True)
        mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs",
                                  self.mount], capture_output=True, text=True)
        if mounted.returncode != 0:
            self.skipTest(f"cannot mount a tmpfs here: {mounted.stderr.strip()}")

    def tearDown(self):
        subprocess.run(["umount", self.mount], capture_output=True)
        self.tmp.cleanup()


class JournalWriteFailureTest(SmallTmpfsTest):
    """The journal failing where the file did not: the message names the journal by its name
    and says that the trial is in the file, which stays whole. A trial's rows go into the file
    (and are flushed) before its journal record is written, so a disk that fills up between the
    two fails the journal alone: a tmpfs whose size leaves room for a trial's rows and not for
    its record (each about 85 kB with every signal kept), found by trying sizes a fifth of a
    record apart."""

    def test_a_failed_journal_record_names_the_journal_and_keeps_the_trial(self):
        out = os.path.join(self.mount, "limited.h5")
        outcomes = []
        for size_kb in range(400, 1400, 16):
            self.mount_tmpfs(f"{size_kb}k")
            done = run("study", PLATE_STUDY, "--out", out, "--trials", "200", "--timeseries",
                       "-1", timeout=120)
            if "journal record is not" in done.stderr:
                break
            outcomes.append((size_kb, done.returncode, done.stderr.strip()[-200:]))
        else:
            self.fail(f"no tmpfs size failed the journal alone: {outcomes}")
        self.assertEqual(done.returncode, 1, done.stderr)
        self.assertIn("the trial is in the file, but its journal record is not", done.stderr)
        self.assertIn(out + ".journal:", done.stderr)
        self.assertNotIn(".journal.tmp", done.stderr)
        failed = int(done.stderr.split("writing trial ")[1].split()[0])
        with open_results(out) as f:
            self.assertEqual(f["trials/id"].shape[0], failed + 1)
        self.assertEqual(run("info", out).returncode, 0)


class FullDiskTest(SmallTmpfsTest):
    """A study on a tmpfs too small for it: a message naming the file and the system's reason,
    exit 1, and the trials before it readable (and resumable elsewhere)."""

    def setUp(self):
        super().setUp()
        self.mount_tmpfs("600k")

    def test_disk_full_before_the_first_trial_is_an_error_not_a_crash(self):
        # 120 kB: the layout fits and the first trial does not; 60 kB: not even the layout.
        # Left to HDF5's exit handler, the failed file would crash the process (a segmentation
        # fault): the command must end with its message and exit code 1 instead.
        out = os.path.join(self.mount, "full.h5")
        for size in ("120k", "60k"):
            with self.subTest(size=size):
                self.mount_tmpfs(size)
                done = run("study", PLATE_STUDY, "--out", out, "--trials", "20")
                self.assertEqual(done.returncode, 1, done.stderr)
                self.assertIn(out, done.stderr)
                self.assertIn("No space left on device", done.stderr)

    def test_export_on_a_full_disk_names_the_file_and_leaves_no_partial_one(self):
        results = os.path.join(self.tmp.name, "export-me.h5")
        done = run("study", PLATE_STUDY, "--out", results, "--trials", "3", "--timeseries", "-1")
        self.assertEqual(done.returncode, 0, done.stderr)
        self.mount_tmpfs("40k")
        csv = os.path.join(self.mount, "csv")
        done = subprocess.run([CLI, "export", results, "--csv", csv, "--timeseries"],
                              capture_output=True, text=True, timeout=60)
        self.assertEqual(done.returncode, 1, done.stderr)
        self.assertIn("No space left on device", done.stderr)
        self.assertNotIn("[Errno", done.stderr)
        self.assertIn("the partial file was removed", done.stderr)
        named = done.stderr.split(": writing failed")[0].split()[-1]
        self.assertTrue(named.startswith(csv), done.stderr)
        self.assertFalse(os.path.exists(named))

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
