"""The Slurm recipes of scripts/slurm/ on a real one-node Slurm of this machine
(slurm_cluster.PrivateSlurm), submitted as the cluster docs write them: the job array of shards
with the dependent merge, the MPI script over two tasks, and a shard cancelled while it runs
then resubmitted with --resume. Each result file equals one process's, dataset for dataset. The
recipes ask for no more than Slurm's default, so they run on the 2-CPU node of CI; a job that
can never start (more CPUs than the node has) fails the test at once, naming Slurm's reason.
Skipped, saying why, where Slurm cannot start (not installed, not root, daemons refusing).

Run by ctest with STEWARTLAB_CLI and STEWARTLAB_SOURCE_DIR set.
"""
import os
import re
import shlex
import time
import unittest

from results_support import (CLI, PLATE_STUDY, SOURCE, TempDirTest, differences, run,
                             trials_in)
from slurm_cluster import PrivateSlurm, job_logs, submitted_job

RECIPES = os.path.join(SOURCE, "scripts", "slurm")
STUDY = shlex.quote(PLATE_STUDY)  # 12 trials of the plate plant: about a second
JOB_TIMEOUT = 120  # s for a group of jobs: under 15 s when the machine is idle
# Long enough for a shard to be cancelled while it runs: 150 trials per shard, about 5 s on
# one core.
LONG = "--trials 300"


def recipe(name):
    return shlex.quote(os.path.join(RECIPES, name))


class SlurmRecipesTest(TempDirTest):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.slurm = PrivateSlurm()
        try:
            cls.slurm.start()
            cls.reference = cls.path("one-process.h5")
            result = run("study", PLATE_STUDY, "--out", cls.reference, "--threads", "1")
            assert result.returncode == 0, result.stderr
        except BaseException:
            cls.slurm.stop()
            super().tearDownClass()
            raise

    @classmethod
    def tearDownClass(cls):
        cls.slurm.stop()  # before the folder the jobs write in goes
        super().tearDownClass()

    def submit(self, script, **env):
        """The docs' submission lines, run by bash in the test's folder with `stewartlab` on
        PATH as the docs assume; returns sbatch's output."""
        path = os.path.dirname(CLI) + os.pathsep + os.environ["PATH"]
        return self.slurm.shell(script, cwd=self.tmp.name, extra_env=dict(env, PATH=path))

    def wait(self, *jobs):
        return self.slurm.wait(set(jobs), JOB_TIMEOUT, self.tmp.name)

    def assert_completed(self, states):
        self.assertTrue(states)
        failed = {job: state for job, state in states.items() if state != "COMPLETED"}
        self.assertEqual(failed, {}, self.logs())

    def logs(self):
        return job_logs(self.tmp.name)

    def test_array_of_shards_then_dependent_merge_is_the_one_process_file(self):
        # The docs' two lines, with 4 shards of the small study.
        out = self.submit(f"""
            jid=$(sbatch --parsable --array=1-4 {recipe('study-array.sbatch')} {STUDY} res)
            sbatch --dependency=afterok:$jid {recipe('study-merge.sbatch')} res 4
            echo "array $jid"
            """)
        merge_line, array_line = out.strip().split("\n")
        array, merge = submitted_job(array_line), submitted_job(merge_line)
        states = self.wait(array, merge)
        self.assertEqual(len(states), 5, states)  # 4 tasks and the merge
        self.assert_completed(states)
        self.assertEqual(differences(self.reference, self.path("res.h5")), [])

    @unittest.skipUnless(os.environ.get("STEWARTLAB_MPI_BUILD") == "1",
                         "stewartlab built without MPI (configure said so)")
    def test_mpi_recipe_over_two_tasks_is_the_one_process_file(self):
        job = submitted_job(self.submit(
            f"sbatch --ntasks=2 {recipe('study-mpi.sbatch')} {STUDY} mpi.h5"))
        self.assert_completed(self.wait(job))
        self.assertEqual(differences(self.reference, self.path("mpi.h5")), [])
        with open(self.path(f"stewartlab-study-{job}.log")) as f:
            log = f.read()
        # Two ranks ran (mpirun --report-bindings: one line per rank).
        self.assertEqual(sorted(set(re.findall(r"MCW rank (\d+)", log))), ["0", "1"], log)

    def test_a_shard_cancelled_while_it_runs_resubmitted_with_resume(self):
        long_reference = self.path("long-one-process.h5")
        result = run("study", PLATE_STUDY, "--out", long_reference, "--threads", "2",
                     *LONG.split())
        self.assertEqual(result.returncode, 0, result.stderr)
        array = submitted_job(self.submit(
            f"sbatch --parsable --array=1-2 {recipe('study-array.sbatch')} {STUDY} cut {LONG}"))
        shard = self.path("cut-shard2-of-2.h5")
        deadline = time.time() + JOB_TIMEOUT
        while trials_in(shard) < 5:
            states = self.slurm.startable({array}, self.tmp.name)
            state = states.get(f"{array}_2", ("unknown", ""))[0]
            if state not in ("PENDING", "RUNNING") or time.time() > deadline:
                self.fail(f"task 2 {state} before it could be cancelled\n{self.logs()}")
            time.sleep(0.1)
        self.slurm.shell(f"scancel {array}_2", cwd=self.tmp.name)
        states = self.wait(array)
        self.assertEqual(states, {f"{array}_1": "COMPLETED", f"{array}_2": "CANCELLED"},
                         self.logs())
        held = trials_in(shard)
        self.assertTrue(5 <= held < 150, held)
        self.assertEqual(run("info", shard).returncode, 0)  # a valid file, every trial whole

        # The docs' rerun of one task, then the merge.
        out = self.submit(f"""
            jid=$(STEWARTLAB_SHARDS=2 sbatch --parsable --array=2 \\
                  {recipe('study-array.sbatch')} {STUDY} cut {LONG} --resume)
            sbatch --dependency=afterok:$jid {recipe('study-merge.sbatch')} cut 2
            echo "rerun $jid"
            """)
        merge_line, rerun_line = out.strip().split("\n")
        rerun, merge = submitted_job(rerun_line), submitted_job(merge_line)
        self.assert_completed(self.wait(rerun, merge))
        self.assertEqual(differences(long_reference, self.path("cut.h5")), [])

    def test_a_rerun_of_task_1_without_the_shard_count_is_refused(self):
        # Alone, --array=1 looks like a whole array of one task; the recipe asks for the count.
        job = submitted_job(self.submit(
            f"sbatch --parsable --array=1 {recipe('study-array.sbatch')} {STUDY} lone --resume"))
        self.assertEqual(self.wait(job), {f"{job}_1": "FAILED"})
        with open(self.path(f"stewartlab-shard-{job}_1.log")) as f:
            self.assertIn("needs STEWARTLAB_SHARDS=N", f.read())


if __name__ == "__main__":
    unittest.main()
