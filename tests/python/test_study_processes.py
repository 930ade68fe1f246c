"""run_study(..., processes=N): a study with Python laws (one registered by an imported module, one
named in the study's python_laws) and a [sweep] on two processes gives the file one process gives
(scripts/compare-results.py), and so do laws of a package's module and of a module loaded from a
file on no import path; a law registered in __main__ is refused naming it; bad values of
processes are InputErrors, and an existing file is refused naming overwrite=True (on one process,
on two, and by merge_results), as is a journal left without its file, which resume=True rebuilds;
SIGINT to the Python process raises KeyboardInterrupt and leaves shard files that resume=True
completes into that same file. Each study with a Python law runs in a child interpreter (its
registry stays its own). A child's failure is reported, not the child it stopped. Run by ctest as
python.study_processes (python3 -m pytest)."""
import os
import re
import signal
import subprocess
import sys
import textwrap
import time

import pytest

import stewartlab as sl
from results_support import CLI, PLATE_STUDY, SOURCE, trials_in

LAW_DIR = os.path.join(SOURCE, "examples", "python_law")
COMPARE = os.path.join(SOURCE, "scripts", "compare-results.py")

# A module whose import registers a law that takes 0.2 s to start each run (so that a test can
# signal a study under way); leg_pid's law otherwise.
SLOW_LAW = """\
import time

import leg_pid
import stewartlab as sl


class SlowPid(leg_pid.LegPid):
    def reset(self, t0):
        time.sleep(0.2)
        super().reset(t0)


sl.register_law("slow_pid", SlowPid,
                params={"kp": 4e6, "ki": 1e6, "kd": 1e4, "preload": leg_pid.demo_preload})
"""


def python(script, cwd, timeout=300):
    """Runs `script` in a child interpreter (the examples' laws on its path) from `cwd`."""
    return subprocess.run([sys.executable, "-c", textwrap.dedent(script)], cwd=cwd,
                          capture_output=True, text=True, timeout=timeout,
                          env=dict(os.environ, PYTHONPATH=os.pathsep.join(
                              [LAW_DIR, os.environ.get("PYTHONPATH", "")])))


def same_file(a, b):
    done = subprocess.run([sys.executable, COMPARE, str(a), str(b)], capture_output=True,
                          text=True)
    assert done.returncode == 0, done.stdout + done.stderr


def law_study(tmp_path, trials, controllers):
    (tmp_path / "slow_pid.py").write_text(SLOW_LAW)
    path = tmp_path / "study.toml"
    path.write_text(f'extends = "{PLATE_STUDY}"\ntrials = {trials}\ntimeseries = 2\n'
                    f'python_laws = ["{os.path.join(LAW_DIR, "py_leg_pid.py")}"]\n'
                    + controllers)
    return path


def test_two_processes_give_the_file_of_one_with_a_sweep_over_python_laws(tmp_path):
    study = law_study(tmp_path, 4, textwrap.dedent("""\
        [controllers.imported]
        law = "slow_pid"
        [controllers.from_key]
        law = "py_leg_pid"
        [controllers.computed_torque]
        [sweep]
        "controllers.imported.kp" = [2e6, 4e6]
        "controllers.computed_torque.kp" = [400.0, 900.0]
        """))
    done = python(f"""
        import os
        import slow_pid  # registers slow_pid: the children import it again
        import stewartlab as sl
        study = sl.load_study({str(study)!r})
        told = []
        one = sl.run_study(study, "one.h5", progress=lambda *p: told.append(p))
        assert told[-1] == (4, 4) and told == sorted(told), told
        two = sl.run_study(study, "two.h5", processes=2, threads=1, progress=True)
        assert (two.trials_total, two.trials_in_file, two.trials_run) == (4, 4, 4)
        assert not os.path.exists("two.h5.parts")
        """, tmp_path)
    assert done.returncode == 0, done.stderr
    assert "run_study: 4/4 trials in two.h5" in done.stderr
    same_file(tmp_path / "one.h5", tmp_path / "two.h5")


def test_a_law_registered_in_main_is_refused_naming_it(tmp_path):
    study = law_study(tmp_path, 2, '[controllers.mine]\nlaw = "main_pid"\n')
    done = python(f"""
        import leg_pid
        import stewartlab as sl
        leg_pid.register("main_pid")  # in __main__: the children cannot import it
        study = sl.load_study({str(study)!r})
        try:
            sl.run_study(study, "never.h5", processes=2)
        except sl.InputError as err:
            print(err)
        else:
            raise SystemExit("not refused")
        """, tmp_path)
    assert done.returncode == 0, done.stderr + done.stdout
    for needle in ('law "main_pid"', "controller mine", "__main__", "put the law"):
        assert needle in done.stdout, done.stdout
    assert not (tmp_path / "never.h5").exists()
    assert not (tmp_path / "never.h5.parts").exists()


@pytest.mark.parametrize("arguments, needle", [
    ({"processes": 0}, "processes must be a whole number of at least 1, got 0"),
    ({"processes": -2}, "got -2"),
    ({"processes": 1.5}, "got 1.5"),
    ({"processes": "2"}, "got '2'"),
    ({"processes": True}, "got True"),
    ({"processes": 2, "resume": True, "overwrite": True}, "exclude each other"),
    ({"processes": 2, "trial": 0}, "trial runs in one process"),
    ({"processes": 2, "progress": 3}, "progress must be None, True or callable"),
    ({"processes": 2, "threads": -1}, "threads must be 0 (one per core) or more, got -1"),
])
def test_bad_values_are_input_errors(tmp_path, arguments, needle):
    study = sl.load_study(PLATE_STUDY, trials=2)
    out = tmp_path / "never.h5"
    with pytest.raises(sl.InputError, match="run_study: ") as err:
        sl.run_study(study, str(out), **arguments)
    assert needle in str(err.value)
    assert not out.exists() and not (tmp_path / "never.h5.parts").exists()


# A module whose import, in run_study's children (RACE set), makes the first child wait at its
# import with SIGINT's default action (as a child signalled before it sets its handler) and the
# second one fail.
RACING_LAW = """\
import os
import signal
import time

import leg_pid
import stewartlab as sl

RACE = os.environ.get("RACE")
if RACE:
    try:
        os.close(os.open(RACE, os.O_CREAT | os.O_EXCL))
    except FileExistsError:
        raise SystemExit("the second child fails at its import")
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    time.sleep(120)
sl.register_law("racing_pid", leg_pid.LegPid,
                params={"kp": 4e6, "ki": 1e6, "kd": 1e4, "preload": leg_pid.demo_preload})
"""


def test_the_child_that_failed_is_reported_not_the_one_it_stopped(tmp_path):
    (tmp_path / "racing_pid.py").write_text(RACING_LAW)
    study = law_study(tmp_path, 2, '[controllers.racing]\nlaw = "racing_pid"\n')
    done = python(f"""
        import os
        import racing_pid
        import stewartlab as sl
        study = sl.load_study({str(study)!r})
        os.environ["RACE"] = os.path.abspath("race")
        try:
            sl.run_study(study, "never.h5", processes=2)
        except RuntimeError as err:
            print(err)
        else:
            raise SystemExit("not refused")
        """, tmp_path, timeout=60)
    assert done.returncode == 0, done.stderr + done.stdout
    assert "the second child fails at its import" in done.stderr
    assert "exit code 1 (its error is above, on stderr)" in done.stdout, done.stdout


@pytest.mark.parametrize("processes", [1, 2])
def test_an_existing_file_is_kept_without_overwrite(tmp_path, processes):
    study = sl.load_study(PLATE_STUDY, trials=2, controllers=["computed_torque"])
    out = tmp_path / "kept.h5"
    out.write_bytes(b"mine")
    # Named as run_study's keywords, on one process (the results file's refusal) as on two.
    with pytest.raises(sl.InputError, match=re.escape(
            "exists: pass overwrite=True to replace it or resume=True to add")):
        sl.run_study(study, str(out), processes=processes)
    assert out.read_bytes() == b"mine"
    sl.run_study(study, str(out), processes=processes, overwrite=True)
    assert trials_in(out) == 2


def test_a_journal_without_its_file_is_refused_then_rebuilt_by_resume(tmp_path):
    # A study killed with finished trials in its journal, its file then lost.
    out = tmp_path / "lost.h5"
    journal = tmp_path / "lost.h5.journal"
    arguments = ["--trials", "4000", "--controllers", "computed_torque"]
    proc = subprocess.Popen([CLI, "study", PLATE_STUDY, *arguments, "--out", str(out), "--quiet"])
    deadline = time.monotonic() + 120
    while not (journal.exists() and journal.stat().st_size > 4096):
        assert proc.poll() is None and time.monotonic() < deadline, "no journal to keep"
        time.sleep(0.01)
    proc.kill()
    proc.wait()
    out.unlink()
    study = sl.load_study(PLATE_STUDY, trials=4000, controllers=["computed_torque"])
    # Refused before any shard runs, as on one process, naming the keywords.
    with pytest.raises(sl.InputError, match=re.escape(
            "is missing: resume=True rebuilds the file from them, overwrite=True discards them")):
        sl.run_study(study, str(out), processes=2)
    assert journal.exists() and not out.exists()
    assert not (tmp_path / "lost.h5.parts").exists()
    # resume=True rebuilds the file from the journal and completes it.
    sl.run_study(study, str(out), processes=2, resume=True)
    assert trials_in(out) == 4000


def test_merge_results_names_its_keyword(tmp_path):
    study = sl.load_study(PLATE_STUDY, trials=2, controllers=["computed_torque"])
    shards = [str(tmp_path / f"shard-{i}.h5") for i in (1, 2)]
    for i, path in enumerate(shards, start=1):
        sl.run_study(study, path, shard=f"{i}/2")
    out = tmp_path / "merged.h5"
    out.write_bytes(b"mine")
    with pytest.raises(sl.InputError, match=re.escape("exists: pass overwrite=True to replace")):
        sl.merge_results(str(out), shards)
    assert out.read_bytes() == b"mine"


def test_ctrl_c_raises_keyboard_interrupt_and_resume_completes_the_file(tmp_path):
    study = law_study(tmp_path, 16, '[controllers.slow]\nlaw = "slow_pid"\n')
    start = textwrap.dedent(f"""
        import sys
        import slow_pid
        import stewartlab as sl
        study = sl.load_study({str(study)!r})
        sl.run_study(study, "two.h5", processes=2, threads=1, resume=sys.argv[1] == "resume")
        """)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([LAW_DIR, os.environ.get("PYTHONPATH",
                                                                                "")]))
    proc = subprocess.Popen([sys.executable, "-c", start, "start"], cwd=tmp_path, env=env,
                            stderr=subprocess.PIPE, text=True)
    parts = [tmp_path / "two.h5.parts" / f"shard-{i}-of-2.h5" for i in (1, 2)]
    deadline = time.monotonic() + 120
    while sum(trials_in(p) for p in parts) < 3:
        assert proc.poll() is None and time.monotonic() < deadline, proc.stderr.read()
        time.sleep(0.1)
    proc.send_signal(signal.SIGINT)
    try:
        stderr = proc.communicate(timeout=60)[1]
    except subprocess.TimeoutExpired:
        proc.kill()
        pytest.fail("no end 60 s after SIGINT")
    assert proc.returncode != 0
    assert "KeyboardInterrupt: run_study stopped by a signal" in stderr, stderr
    assert "processes=2, resume=True" in stderr, stderr
    assert not (tmp_path / "two.h5").exists()
    kept = sum(trials_in(p) for p in parts)
    assert 3 <= kept < 16, kept
    assert f"{kept} finished trials" in stderr, stderr
    resumed = subprocess.run([sys.executable, "-c", start, "resume"], cwd=tmp_path, env=env,
                             capture_output=True, text=True, timeout=300)
    assert resumed.returncode == 0, resumed.stderr
    assert not (tmp_path / "two.h5.parts").exists()
    one = python(f"""
        import slow_pid
        import stewartlab as sl
        sl.run_study(sl.load_study({str(study)!r}), "one.h5")
        """, tmp_path)
    assert one.returncode == 0, one.stderr
    same_file(tmp_path / "one.h5", tmp_path / "two.h5")


def test_a_law_in_a_package_and_one_loaded_from_its_file_are_imported_again(tmp_path):
    # The package's module imports its sibling relatively, which works only when the children
    # import it by its name; the loose module is on no path, so they can only load its file.
    package = tmp_path / "lab_laws"
    package.mkdir()
    (package / "__init__.py").write_text("")
    (package / "gains.py").write_text("KP = 4e6\n")
    (package / "pkg_pid.py").write_text(textwrap.dedent("""\
        import leg_pid
        import stewartlab as sl

        from . import gains

        sl.register_law("pkg_pid", leg_pid.LegPid,
                        params={"kp": gains.KP, "ki": 1e6, "kd": 1e4,
                                "preload": leg_pid.demo_preload})
        """))
    loose = tmp_path / "elsewhere"
    loose.mkdir()
    (loose / "loose_pid.py").write_text(textwrap.dedent("""\
        import leg_pid
        import stewartlab as sl

        sl.register_law("loose_pid", leg_pid.LegPid,
                        params={"kp": 3e6, "ki": 1e6, "kd": 1e4,
                                "preload": leg_pid.demo_preload})
        """))
    study = law_study(tmp_path, 3, textwrap.dedent("""\
        [controllers.packaged]
        law = "pkg_pid"
        [controllers.loose]
        law = "loose_pid"
        """))
    done = python(f"""
        import importlib.util
        import lab_laws.pkg_pid
        import stewartlab as sl
        spec = importlib.util.spec_from_file_location("loose_pid", {str(loose / "loose_pid.py")!r})
        spec.loader.exec_module(importlib.util.module_from_spec(spec))
        study = sl.load_study({str(study)!r})
        sl.run_study(study, "one.h5")
        sl.run_study(study, "two.h5", processes=2, threads=1)
        """, tmp_path)
    assert done.returncode == 0, done.stderr
    same_file(tmp_path / "one.h5", tmp_path / "two.h5")
