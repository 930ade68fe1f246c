"""Python laws in the stock command (`stewartlab study --python-law FILE.py`, a study's
`python_laws`): an embedded interpreter per process imports the file, whose register_law puts
the law in the command's registry. A Python law with a [sweep] gives the same file on two
threads, under `mpirun -n 2`, as two shards merged and grown by --resume as on one thread; the
file records the law file (path, SHA-256, laws); a file that raises or registers nothing is
exit 2 naming it.

Run by ctest with STEWARTLAB_CLI, STEWARTLAB_SOURCE_DIR and STEWARTLAB_MPIEXEC (mpirun; empty
in a build without MPI) set.
"""
import hashlib
import os
import subprocess
import unittest

import h5py

from results_support import CLI, PLATE_STUDY, SOURCE, TempDirTest, config_of, differences, run

MPIEXEC = os.environ.get("STEWARTLAB_MPIEXEC", "")
LAW_FILE = os.path.join(SOURCE, "examples", "python_law", "py_leg_pid.py")

# The plate study with the Python leg PID swept over its own gain beside a built-in law.
STUDY = f'''extends = "{PLATE_STUDY}"
name = "python_law_command"
trials = 4
python_laws = ["{LAW_FILE}"]

[controllers.py_leg_pid]
[controllers.computed_torque]

[sweep]
"controllers.py_leg_pid.kp" = [2e6, 4e6]
'''


class PythonLawCommandTest(TempDirTest):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.study = cls.write("study.toml", STUDY)
        cls.one = cls.path("one.h5")
        result = run("study", cls.study, "--threads", "1", "--out", cls.one)
        assert result.returncode == 0, result.stderr

    def same_as_one(self, out):
        self.assertEqual(differences(self.one, out), [])

    def test_the_file_records_the_law_file_and_runs_every_variant(self):
        config = config_of(self.one)
        with h5py.File(self.one, "r") as f:
            self.assertEqual(sorted(f["runs"]), ["computed_torque", "py_leg_pid[kp=2e+06]",
                                                 "py_leg_pid[kp=4e+06]"])
        with open(LAW_FILE, "rb") as f:
            sha256 = hashlib.sha256(f.read()).hexdigest()
        self.assertEqual(config["law_libraries"],
                         {LAW_FILE: {"kind": "python", "sha256": sha256, "laws": ["py_leg_pid"]}})

    def test_two_threads_give_the_same_file(self):
        out = self.path("threads.h5")
        result = run("study", self.study, "--threads", "2", "--out", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.same_as_one(out)

    @unittest.skipUnless(MPIEXEC, "a build without MPI")
    def test_mpirun_with_two_ranks_gives_the_same_file(self):
        out = self.path("mpi.h5")
        result = subprocess.run([MPIEXEC, "-n", "2", "--oversubscribe", CLI, "study", self.study,
                                 "--threads", "1", "--out", out],
                                capture_output=True, text=True, timeout=600)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.same_as_one(out)

    def test_shards_merged_and_a_resumed_file_give_the_same_file(self):
        halves = [self.path(f"half{i}.h5") for i in (1, 2)]
        for i, out in enumerate(halves, start=1):
            result = run("study", self.study, "--shard", f"{i}/2", "--out", out)
            self.assertEqual(result.returncode, 0, result.stderr)
        merged = self.path("merged.h5")
        result = run("merge", merged, *halves)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.same_as_one(merged)
        grown = self.path("grown.h5")
        for extra in (["--trials", "2"], ["--resume"]):
            result = run("study", self.study, "--out", grown, *extra)
            self.assertEqual(result.returncode, 0, result.stderr)
        self.same_as_one(grown)

    def test_the_option_adds_the_file_as_the_study_key_does(self):
        study = self.path("optionless.toml")
        with open(study, "w") as f:
            f.write(STUDY.replace(f'python_laws = ["{LAW_FILE}"]\n', ""))
        out = self.path("option.h5")
        result = run("study", study, "--python-law", LAW_FILE, "--out", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(config_of(out)["study"]["python_laws"], [LAW_FILE])

    def test_a_python_law_runs_on_one_thread_by_default_and_says_so(self):
        """Two threads of one process only take turns at a Python law (the GIL), slower than one:
        without --threads such a study runs one worker thread and says why; --threads 2 still
        runs two."""
        idents = self.path("idents.txt")
        law = self.write("thread_law.py", f"""import sys, threading
sys.path.insert(0, {os.path.dirname(LAW_FILE)!r})
import leg_pid
import stewartlab as sl

seen = set()

class Recorded(leg_pid.LegPid):
    def compute(self, measurement, reference, dt):
        if threading.get_ident() not in seen:  # each calling thread once, in the file
            seen.add(threading.get_ident())
            with open({idents!r}, "a") as f:
                f.write(f"{{threading.get_ident()}}\\n")
        return super().compute(measurement, reference, dt)

sl.register_law("thread_pid", Recorded, params={{"kp": (4e6, "N/m", "gain"),
    "ki": (1e6, "N/(m s)", "gain"), "kd": (1e4, "N s/m", "gain"),
    "preload": (leg_pid.demo_preload, "N", "preload")}})
""")
        study = self.write("thread_study.toml", f'''extends = "{PLATE_STUDY}"
trials = 4
python_laws = ["{law}"]
[run]
duration = 0.05
[controllers.thread_pid]
''')
        for extra, threads in (([], 1), (["--threads", "2"], 2)):
            if os.path.exists(idents):
                os.remove(idents)
            result = run("study", study, *extra, "--out", self.path("t.h5"), "--overwrite")
            self.assertEqual(result.returncode, 0, result.stderr)
            with open(idents) as f:
                self.assertEqual(len(f.read().split()), threads, extra)
            said = "note: one worker thread: controller 'thread_pid' has a Python law"
            if not extra and os.cpu_count() > 1:
                self.assertIn(said, result.stderr)
            else:
                self.assertNotIn(said, result.stderr)

    def test_a_file_that_raises_or_registers_nothing_is_exit_2_naming_it(self):
        for name, text, needle in (("raises.py", "raise RuntimeError('no law here')\n",
                                    "no law here"),
                                   ("silent.py", "x = 1\n", "registers no law"),
                                   ("missing.py", None, "no such file")):
            path = self.path(name)
            if text is not None:
                with open(path, "w") as f:
                    f.write(text)
            result = run("laws", "--python-law", path)
            self.assertEqual(result.returncode, 2, result.stderr)
            self.assertIn(path, result.stderr)
            self.assertIn(needle, result.stderr)


if __name__ == "__main__":
    unittest.main()
