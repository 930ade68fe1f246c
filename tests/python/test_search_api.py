"""stewartlab.run_search: the search from Python writes the file `stewartlab search` writes with
the same arguments (every dataset and attribute but the creation time and the checksums), and
returns the worst the file holds, the command's replay words and its noise-seed range; a loaded
Study searches as its file does; Ctrl-C stops it between batches with the finished evaluations
in the file, and resume=True completes that file into the command's (and refuses another
search's file, leaving it as it was); bad input raises InputError naming the keyword (budget=0;
a [sweep] law's the law given; stop_wait out of 0 .. 1e6).

Run by ctest (python.search_api) with the build's module on the path and STEWARTLAB_CLI set."""
import os
import re
import shlex
import signal
import threading
import time

import h5py
import numpy as np
import pytest

import stewartlab as sl
import stewartlab.results as sr
import stewartlab.search as ss
from results_support import SOURCE, TempDirTest, differences, run

ROBUSTNESS = os.path.join(SOURCE, "studies", "robustness.toml")
REQUIREMENTS = os.path.join(SOURCE, "studies", "robustness-requirements.toml")
PAPER_RN_GAINS = os.path.join(SOURCE, "studies", "paper-rn-gains.toml")  # a [sweep] law
SHORT = ["run.duration=0.3", "run.final_window=0.1"]  # short runs: the test is of the search


def sets(settings):
    return [w for s in settings for w in ("--set", s)]


def contents(path):
    with open(path, "rb") as f:
        return f.read()


def printed(stdout, prefix):
    return next(line for line in stdout.splitlines() if line.startswith(prefix))[len(prefix):]


class RunSearchTest(TempDirTest):
    def test_the_python_search_writes_the_commands_file_and_returns_its_worst(self):
        by_cli, by_python = self.path("cli.h5"), self.path("python.h5")
        done = run("search", ROBUSTNESS, "--law", "tsmc_prototype", "--objective", "final_error",
                   "--budget", "20", "--plant", "task_space", *sets(SHORT), "--noise-seeds", "3",
                   "--threads", "2", "--out", by_cli, "--quiet")
        assert done.returncode == 0, done.stderr
        found = sl.run_search(ROBUSTNESS, law="tsmc_prototype", objective="final_error",
                              budget=20, plant="task_space", settings=SHORT, noise_seeds=3,
                              threads=2, out=by_python)
        assert differences(by_cli, by_python) == []
        # What it returns is the file's worst (stewartlab.search, from h5py's numbers).
        s = ss.read(sr.open(by_python))
        k = s.worst
        assert found.evaluations == s.trial_ids.size == 20
        assert found.trial == s.trial_ids[k]
        assert found.value == s.values[k]
        assert found.status == "ok" and found.objective == "final_error"
        assert found.objective_units == s.units == "m"
        assert found.point == {d.key: v for d, v in zip(s.box, s.points[k])}
        assert found.units == {d.key: d.units for d in s.box}
        # The command's printed replay and noise range (6 digits).
        printed_replay = shlex.split(printed(done.stdout, "replay: "))
        assert found.replay == printed_replay
        low, mid, high = (float(v) for v in re.search(
            r"min (\S+), median (\S+), max (\S+) ", printed(done.stdout, "noise seeds: ")).groups())
        assert len(found.noise_values) == 3
        assert np.allclose(found.noise_range, (low, mid, high), rtol=1e-5)
        assert found.value in found.noise_values  # seed 0's is the search's own

    def test_a_loaded_study_and_a_requirement_objective(self):
        by_cli, by_python = self.path("req-cli.h5"), self.path("req-python.h5")
        done = run("search", REQUIREMENTS, "--law", "tsmc_prototype", "--objective",
                   "requirement", "force", "--budget", "3", "--method", "sobol", "--plant",
                   "task_space", "--noise-seeds", "0", "--out", by_cli, "--quiet")
        assert done.returncode == 0, done.stderr
        # (Its requirements' intervals need the whole run.)
        study = sl.load_study(REQUIREMENTS, plant="task_space")
        found = sl.run_search(study, law="tsmc_prototype", objective=["requirement", "force"],
                              budget=3, method="sobol", noise_seeds=0, out=by_python)
        assert differences(by_cli, by_python) == []
        s = ss.read(sr.open(by_python))
        assert found.objective == "force" and s.requirement
        assert found.value == found.margins["force"] == s.values.min()
        assert found.noise_values == [] and found.noise_range is None

    def test_ctrl_c_stops_between_batches(self):
        out = self.path("stopped.h5")
        # The 16 corners, then the swarm's generations of 8: a SIGINT during the search stops
        # it after the running batch.
        timer = threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGINT))
        timer.start()
        with pytest.raises(KeyboardInterrupt) as stopped:
            sl.run_search(ROBUSTNESS, law="tsmc_prototype", objective="itse", budget=10000,
                          plant="task_space", settings=["run.duration=0.3"], noise_seeds=0,
                          out=out)
        timer.join()
        count = int(re.search(r"(\d+) evaluations are in", str(stopped.value)).group(1))
        assert 16 <= count < 10000 and (count - 16) % 8 == 0
        assert sr.open(out).trial_ids.size == count

    def test_a_stopped_search_resumed_is_the_commands_file(self):
        out, whole = self.path("resumed.h5"), self.path("resumed-cli.h5")
        # 16 corners, then 4 generations of 8: a SIGINT once the corners are in stops the
        # search after the running generation.
        # Runs of 3 s on one thread: a generation lasts long enough for the signal to land in it.
        settings = ["run.duration=3", "run.final_window=0.1"]
        search = dict(law="tsmc_prototype", objective="itse", budget=48, plant="task_space",
                      settings=settings, noise_seeds=0, threads=1)
        ended = threading.Event()

        def trials_now():
            # As another process reads it (HDF5 here is the writer's: one open file per path).
            found = re.search(r"trials: (\d+) of", run("info", out).stdout)
            return int(found.group(1)) if found else 0

        def stop_after_the_corners():
            while trials_now() < 16 and not ended.is_set():
                time.sleep(0.01)
            if not ended.is_set():
                os.kill(os.getpid(), signal.SIGINT)
        stopper = threading.Thread(target=stop_after_the_corners)
        stopper.start()
        try:
            with pytest.raises(KeyboardInterrupt):
                sl.run_search(ROBUSTNESS, **search, out=out)
        finally:
            ended.set()
            stopper.join()
        assert 16 <= sr.open(out).trial_ids.size < 48
        found = sl.run_search(ROBUSTNESS, **{**search, "threads": 2}, out=out, resume=True)
        done = run("search", ROBUSTNESS, "--law", "tsmc_prototype", "--objective", "itse",
                   "--budget", "48", "--plant", "task_space", *sets(settings), "--noise-seeds", "0",
                   "--out", whole, "--quiet")
        assert done.returncode == 0, done.stderr
        assert differences(out, whole) == []
        assert found.evaluations == 48
        assert f"trial {found.trial} of" in printed(done.stdout, "worst: ")
        # Refused, as another search's (its budget; its draws edited from trial 5 on), the
        # file stays as it was, with nothing beside it.
        with pytest.raises(sl.InputError, match="search.budget"):
            sl.run_search(ROBUSTNESS, **{**search, "budget": 40}, out=out, resume=True)
        with h5py.File(out, "r+") as f:
            f["trials/params/payload_mass"][5] += 1.0
        edited = contents(out)
        with pytest.raises(sl.InputError, match="trial 5 holds payload_mass") as refused:
            sl.run_search(ROBUSTNESS, **search, out=out, resume=True)
        assert "resume=True continues only the search that wrote it" in str(refused.value)
        assert contents(out) == edited
        assert [p for p in os.listdir(self.tmp.name) if p.startswith("resumed.h5.")] == []

    def test_the_files_refusals_name_the_keywords_the_command_its_options(self):
        existing = self.write("existing.h5", "mine")
        search = dict(law="tsmc_prototype", objective="itse", budget=2, plant="task_space")
        with pytest.raises(sl.InputError) as refused:
            sl.run_search(ROBUSTNESS, **search, out=existing)
        assert "exists: pass overwrite=True to replace it or resume=True to add" in str(
            refused.value)
        assert "--" not in str(refused.value)
        done = run("search", ROBUSTNESS, "--law", "tsmc_prototype", "--objective", "itse",
                   "--budget", "2", "--plant", "task_space", "--out", existing)
        assert done.returncode == 2, done.stderr
        assert "exists: pass --overwrite to replace it or --resume to add" in done.stderr
        with open(existing) as f:
            assert f.read() == "mine"
        with pytest.raises(sl.InputError, match=re.escape("(drop resume=True to start it)")):
            sl.run_search(ROBUSTNESS, **search, out=self.path("missing.h5"), resume=True)

    def test_a_sweeps_law_and_stop_wait_are_named(self):
        with pytest.raises(sl.InputError, match=re.escape("law=robust_nonlinear: names")):
            sl.run_search(PAPER_RN_GAINS, law="robust_nonlinear", objective="itse", budget=2,
                          out=self.path("sweep.h5"))
        for wait in (-1.0, 2e6, float("nan")):
            with pytest.raises(sl.InputError, match="stop_wait"):
                sl.run_search(ROBUSTNESS, law="tsmc_prototype", objective="itse", budget=2,
                              plant="task_space", stop_wait=wait, out=self.path("wait.h5"))
        assert not os.path.exists(self.path("sweep.h5"))
        assert not os.path.exists(self.path("wait.h5"))

    def test_bad_input_raises_input_error(self):
        common = dict(law="tsmc_prototype", budget=2, plant="task_space",
                      out=self.path("bad.h5"))
        cases = [
            (dict(objective="itse", method="grid"), "method='grid': unknown"),
            (dict(objective="overshoot"), "objective='overshoot': unknown objective"),
            (dict(objective="itse", noise_seeds=-1), "noise_seeds=-1: must be"),
            (dict(objective="itse", verify="rigid"), "verify='rigid': unknown"),
            (dict(objective="itse", budget=0), "budget=0: must be"),
            (dict(objective="itse", threads=-1), "threads=-1: must be"),
            (dict(objective="itse", resume=True, overwrite=True),
             "resume and overwrite exclude each other"),
        ]
        for extra, words in cases:
            with pytest.raises(sl.InputError, match=re.escape(words)):
                sl.run_search(ROBUSTNESS, **{**common, **extra})
        assert not os.path.exists(common["out"])
        short = sl.load_study(ROBUSTNESS, duration=0.3)
        with pytest.raises(sl.InputError, match="duration=0.3"):
            sl.run_search(short, law="tsmc_prototype", objective="itse", budget=2)
