"""A study under mpirun (rank 0 writes, every rank runs (trial, controller) runs handed out one at
a time): the file is the single-process file dataset for dataset (wall times aside) whatever
the rank and thread counts; Ctrl-C on mpirun, or a worker rank killed with kill -9, leaves a
valid file that --resume completes to the same numbers, and that `info --require-complete`
calls incomplete (exit 1) until then; mpirun's exit codes are those
docs/guide/mpi-exit-codes.md documents. A search under mpirun (its batches shared by the ranks)
writes the single-process file too, and a search killed on one process and resumed on two ranks
is the uninterrupted one.

Run by ctest with STEWARTLAB_CLI, STEWARTLAB_SOURCE_DIR and STEWARTLAB_MPIEXEC (mpirun) set, and
OMPI_ALLOW_RUN_AS_ROOT(_CONFIRM) for CI's root.
"""
import os
import signal
import subprocess
import time
import unittest

from results_support import (CLI, PLATE_STUDY, SANITIZED, SOURCE, TempDirTest, differences, run,
                             trials_in)
from test_search_resume import SEARCH, killed_search

MPIEXEC = os.environ["STEWARTLAB_MPIEXEC"]
# Long enough to interrupt after its 5th trial: about 10 s on one core, and under the
# sanitizers, whose build runs a trial several times slower, with 40 trials.
LONG_TRIALS = 40 if SANITIZED else 300
LONG = ("--trials", str(LONG_TRIALS))


def mpirun(ranks, *args, launcher=(), **popen):
    command = [MPIEXEC, "-n", str(ranks), "--oversubscribe", *launcher, CLI, *args]
    if popen:
        return subprocess.Popen(command, **popen)
    return subprocess.run(command, capture_output=True, text=True, timeout=600)


def children(pid):
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as f:
                    if int(f.read().rsplit(")", 1)[1].split()[1]) == pid:
                        found.append(int(entry))
            except (OSError, IndexError, ValueError):
                pass
    return found


def rank_of(pid):
    try:
        with open(f"/proc/{pid}/environ", "rb") as f:
            for item in f.read().split(b"\0"):
                if item.startswith(b"OMPI_COMM_WORLD_RANK="):
                    return int(item.split(b"=")[1])
    except OSError:
        pass
    return None


class MpiStudyTest(TempDirTest):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.reference = cls.path("one-thread.h5")
        result = run("study", PLATE_STUDY, "--out", cls.reference, "--threads", "1")
        assert result.returncode == 0, result.stderr

    def test_same_file_whatever_the_ranks_and_threads(self):
        two_threads = self.path("two-threads.h5")
        result = run("study", PLATE_STUDY, "--out", two_threads, "--threads", "2")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(differences(self.reference, two_threads), [])
        for ranks, threads in ((2, 1), (2, 2), (3, 1)):
            out = self.path(f"mpi-{ranks}x{threads}.h5")
            result = mpirun(ranks, "study", PLATE_STUDY, "--out", out, "--threads", str(threads))
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertEqual(differences(self.reference, out), [], (ranks, threads))
            # Rank 0 alone prints.
            self.assertEqual(result.stdout.count("medians"), 1, result.stdout)

    def test_a_search_writes_the_single_process_file(self):
        # 16 corners and two swarm generations of 8: three batches, each spread over the ranks.
        search = ("search", os.path.join(SOURCE, "studies", "robustness.toml"), "--law",
                  "tsmc_prototype", "--objective", "itse", "--budget", "32", "--plant",
                  "task_space", "--set", "run.duration=0.2", "--noise-seeds", "3", "--threads",
                  "1", "--quiet")
        one = self.path("search-one.h5")
        alone = run(*search, "--out", one)
        self.assertEqual(alone.returncode, 0, alone.stderr)
        for ranks in (2, 3):
            out = self.path(f"search-mpi-{ranks}.h5")
            result = mpirun(ranks, *search, "--out", out)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertEqual(differences(one, out), [], ranks)
            # Rank 0 alone prints, the same worst and noise range (the re-runs shared too).
            def outcome(stdout, path):
                return [line.replace(path, "F") for line in stdout.splitlines()
                        if line.startswith(("worst: ", "noise seeds: "))]
            self.assertEqual(outcome(result.stdout, out), outcome(alone.stdout, one))
            self.assertEqual(len(outcome(result.stdout, out)), 2, result.stdout)

    def test_a_killed_search_resumed_on_two_ranks_is_the_uninterrupted_one(self):
        whole = self.path("search-whole.h5")
        done = run(*SEARCH, "--out", whole, "--quiet")
        self.assertEqual(done.returncode, 0, done.stderr)
        out = self.path("search-killed.h5")
        held = killed_search(out, 17)  # in the swarm's first generation
        self.assertTrue(17 <= held < 32, f"{held} evaluations when killed")
        resumed = mpirun(2, *SEARCH, "--resume", "--threads", "1", "--out", out, "--quiet")
        self.assertEqual(resumed.returncode, 0, resumed.stderr)
        self.assertEqual(differences(out, whole), [])
        self.assertIn(f"wrote {out} (32 evaluations)", resumed.stderr)

    def interrupted_then_resumed(self, name, interrupt, launcher=()):
        out = self.path(name)
        proc = mpirun(3, "study", PLATE_STUDY, "--out", out, "--threads", "1", *LONG,
                      launcher=launcher, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                      text=True)
        deadline = time.time() + 300
        while trials_in(out) < 5 and proc.poll() is None and time.time() < deadline:
            time.sleep(0.05)
        self.assertIsNone(proc.poll(), "the study ended before it could be interrupted")
        interrupt(proc)
        _, err = proc.communicate(timeout=300)  # never hangs: a lost rank ends the job
        if not launcher:
            self.assertNotEqual(proc.returncode, 0, err)
        info = run("info", out)
        self.assertEqual(info.returncode, 0, info.stderr)  # valid: every checksum verified
        held = trials_in(out)
        self.assertGreaterEqual(held, 5)
        self.assertLess(held, LONG_TRIALS)
        # The check a batch script runs after mpirun, whatever mpirun exited with.
        check = run("info", out, "--require-complete")
        self.assertEqual(check.returncode, 1, check.stderr)
        self.assertIn(f"{out} is incomplete ({held} of {LONG_TRIALS} trials)", check.stderr)
        self.assertIn("--resume", check.stderr)
        resumed = run("study", PLATE_STUDY, "--out", out, "--threads", "2", "--resume", *LONG)
        self.assertEqual(resumed.returncode, 0, resumed.stderr)
        self.assertEqual(differences(self.uninterrupted_long_study(), out), [])
        check = run("info", out, "--require-complete")
        self.assertEqual(check.returncode, 0, check.stderr)
        return proc.returncode, err

    @classmethod
    def uninterrupted_long_study(cls):
        """The LONG study run whole, once for the three interruption tests."""
        if not hasattr(cls, "whole"):
            whole = cls.path("whole.h5")
            result = run("study", PLATE_STUDY, "--out", whole, "--threads", "2", *LONG)
            assert result.returncode == 0, result.stderr
            cls.whole = whole
        return cls.whole

    def test_ctrl_c_on_mpirun_leaves_a_file_resume_completes(self):
        self.interrupted_then_resumed("sigint.h5", lambda proc: proc.send_signal(signal.SIGINT))

    def test_sigusr1_on_mpirun_stops_the_study_with_exit_130(self):
        # mpirun 4.1 does not pass SIGINT or SIGTERM on (it ends the ranks and exits 1), but it
        # forwards SIGUSR1 to every rank: rank 0 stops as on Ctrl-C, the workers ignore it, and
        # mpirun exits with rank 0's 130.
        out = self.path("sigusr1.h5")
        proc = mpirun(2, "study", PLATE_STUDY, "--out", out, "--threads", "1", *LONG,
                      stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        deadline = time.time() + 120
        while trials_in(out) < 3 and proc.poll() is None and time.time() < deadline:
            time.sleep(0.05)
        self.assertIsNone(proc.poll(), "the study ended before it could be interrupted")
        proc.send_signal(signal.SIGUSR1)
        _, err = proc.communicate(timeout=120)
        self.assertEqual(proc.returncode, 130, err)
        self.assertIn("run again with --resume", err)
        held = trials_in(out)
        self.assertGreaterEqual(held, 3)
        self.assertLess(held, LONG_TRIALS)

    def test_a_killed_worker_rank_leaves_a_file_resume_completes(self):
        def kill_worker(proc):
            workers = [p for p in children(proc.pid) if rank_of(p) == 1]
            self.assertEqual(len(workers), 1, children(proc.pid))
            os.kill(workers[0], signal.SIGKILL)

        self.interrupted_then_resumed("killed.h5", kill_worker)

    def test_rank_0_gives_up_on_a_lost_rank_when_mpirun_keeps_the_job(self):
        # With --enable-recovery mpirun does not end the job when a rank dies: rank 0 notices
        # the silence (STEWARTLAB_RANK_TIMEOUT, 10 s here) and ends it.
        def kill_worker(proc):
            workers = [p for p in children(proc.pid) if rank_of(p) == 2]
            os.kill(workers[0], signal.SIGKILL)

        code, err = self.interrupted_then_resumed("lost.h5", kill_worker,
                                                  launcher=("--enable-recovery",))
        self.assertIn("MPI rank 2 was lost", err)
        self.assertIn("--resume completes it", err)
        # Rank 0 calls MPI_Abort(1), yet mpirun 4.1 exits 0 (docs/guide/mpi-exit-codes.md, which
        # sends batch scripts to `info --require-complete`, checked above): should an Open MPI
        # release pass the failure on, this fails and the page needs its table row changed.
        self.assertEqual(code, 0, "mpirun --enable-recovery exit code changed: update "
                         "docs/guide/mpi-exit-codes.md\n" + err)


if __name__ == "__main__":
    unittest.main()
