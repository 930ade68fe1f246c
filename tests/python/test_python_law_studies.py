"""Python laws in studies through the bindings: a [sweep] over a Python law's own key, a
built-in law's key and a plant key; Ctrl-C while a run is stuck in a Python law or its plant;
run_study's bad arguments. Each Python law's study runs in a child interpreter: a failure there
(a fatal error of the interpreter, a hang) is a failed test, not a dead test runner. Run by ctest
as python.bindings (python3 -m pytest)."""
import math
import os
import signal
import subprocess
import sys
import textwrap
import time

import h5py
import numpy as np
import pytest

import stewartlab as sl
import stewartlab.results as sr
from results_support import PLATE_STUDY, SOURCE, differences, trials_in

LAW_DIR = os.path.join(SOURCE, "examples", "python_law")


def python(script, *args, timeout=120):
    """Runs `script` in a child interpreter with this one's path; returns the finished process."""
    return subprocess.run([sys.executable, "-c", textwrap.dedent(script), *args],
                          capture_output=True, text=True, timeout=timeout)


def test_a_sweep_over_a_python_law_a_builtin_law_and_the_plant(tmp_path):
    """load_study used to abort the interpreter (rc 134, "PyThreadState_Get: the function must be
    called with the GIL held") for any [sweep] of a study with a Python law."""
    study = tmp_path / "sweep.toml"
    study.write_text(textwrap.dedent(f"""\
        extends = "{PLATE_STUDY}"
        trials = 2
        timeseries = 1
        [plant]
        type = "task_space"
        [controllers.python]
        law = "py_leg_pid"
        [controllers.tsmc_prototype]
        [sweep]
        "controllers.python.kp" = [2e6, 4e6]
        "controllers.tsmc_prototype.k1" = [1000, 5000]
        "plant.friction_smoothing_velocity" = [0.01, 0.02]
        """))
    one, two = tmp_path / "one.h5", tmp_path / "two.h5"
    done = python(f"""
        import sys
        sys.path.insert(0, {LAW_DIR!r})
        import leg_pid
        import stewartlab as sl
        leg_pid.register("py_leg_pid")
        study = sl.load_study({str(study)!r})
        for threads, out in ((1, {str(one)!r}), (2, {str(two)!r})):
            assert sl.run_study(study, out, threads=threads).trials_in_file == 2
        """)
    assert done.returncode == 0, done.stderr
    assert differences(str(one), str(two)) == []
    with h5py.File(one, "r") as f:
        names = [str(c) for c in f.attrs["controllers"]]
        assert len(names) == 8  # 2 kp x 2 plant values, 2 k1 x 2 plant values
        runs = {c: f["runs"][c] for c in names}
        python_variants = [c for c in names if runs[c].attrs["base_controller"] == "python"]
        assert len(python_variants) == 4
        for c in python_variants:
            attrs = runs[c].attrs
            assert list(attrs["sweep_keys"]) == ["controllers.python.kp",
                                                 "plant.friction_smoothing_velocity"]
            # The swept value reached the law's resolved parameters.
            assert attrs["kp"] == attrs["sweep_values"][0]
        # Each key reached the runs: the variants' errors differ.
        itse = {tuple(runs[c].attrs["sweep_values"]): runs[c]["itse"][()]
                for c in python_variants}
        assert not np.array_equal(itse[(2e6, 0.01)], itse[(4e6, 0.01)])
        assert not np.array_equal(itse[(2e6, 0.01)], itse[(2e6, 0.02)])
        tsmc = [runs[c]["itse"][()] for c in names if c.startswith("tsmc_prototype[k1=")]
        assert not np.array_equal(tsmc[0], tsmc[2])


STUCK_LAW = """
    import sys, time
    import numpy as np
    import stewartlab as sl
    how, study, out = sys.argv[1:4]
    runs = 0

    class Law:
        # The first three runs end; the fourth never does: it sleeps, spins, or asks for 1e300 N.
        def __init__(self, model, params):
            global runs
            runs += 1
            self.stuck = runs > 3 and how != "never"

        def compute(self, measurement, reference, dt):
            if self.stuck and how == "sleep":
                time.sleep(3600)
            while self.stuck and how == "spin":
                pass
            return np.full(6, 1e300 if self.stuck else 0.0)

    sl.register_law("stuck", Law)
    loaded = sl.load_study(study, controllers=["stuck"])
"""


def stuck_study(tmp_path):
    path = tmp_path / "stuck.toml"
    path.write_text(f'extends = "{PLATE_STUDY}"\ntrials = 20\ntimeseries = 0\n'
                    '[controllers.stuck]\n')
    return str(path)


def start_stuck(study, out, how, stop_wait):
    script = textwrap.dedent(STUCK_LAW) + (
        f"sl.run_study(loaded, out, threads=1, stop_wait={stop_wait})\n")
    proc = subprocess.Popen([sys.executable, "-c", script, how, study, out],
                            stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while trials_in(out) < 3:
        assert proc.poll() is None and time.monotonic() < deadline, proc.stderr.read()
        time.sleep(0.1)
    time.sleep(0.5)  # the fourth run is under way, and stuck
    return proc


def stderr_at_end(proc, failure):
    """The stderr of `proc` once it has ended within 15 s; else it is killed and the test fails."""
    try:
        return proc.communicate(timeout=15)[1]
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        pytest.fail(failure)


def test_a_law_asking_for_1e300_newtons_ends_its_runs_as_diverged(tmp_path):
    """The plate plant used to integrate such a run without end: its steps are bounded per
    control period (lib/stewartlab/plant/step_limit.hpp), so the study ends by itself."""
    study, out = stuck_study(tmp_path), str(tmp_path / "huge.h5")
    done = python(textwrap.dedent(STUCK_LAW) + "sl.run_study(loaded, out, threads=1)\n",
                  "huge_force", study, out)
    assert done.returncode == 0, done.stderr
    results = sr.open(out)
    status, message = list(results.status("stuck")), list(results.message("stuck"))
    assert status[:3] == ["ok"] * 3 and status[3:] == ["diverged"] * 17, status
    assert all("integration steps in one control period" in m for m in message[3:]), message


@pytest.mark.parametrize("how", ["sleep", "spin"])
def test_ctrl_c_ends_run_study_within_stop_wait_when_a_run_is_stuck(tmp_path, how):
    """SIGINT while a run never ends: KeyboardInterrupt once stop_wait is over (it used to wait
    for the stuck run forever), the finished trials in the file, which resume completes."""
    study, out = stuck_study(tmp_path), str(tmp_path / "stuck.h5")
    proc = start_stuck(study, out, how, stop_wait=2)
    signalled = time.monotonic()
    proc.send_signal(signal.SIGINT)
    stderr = stderr_at_end(proc, f"no end 15 s after SIGINT ({how})")
    took = time.monotonic() - signalled
    assert "KeyboardInterrupt" in stderr, stderr
    assert 2 <= took < 6, took
    assert "3 finished trials" in stderr, stderr
    assert trials_in(out) == 3
    resumed = python(textwrap.dedent(STUCK_LAW) + "sl.run_study(loaded, out, resume=True)\n",
                     "never", study, out)
    assert resumed.returncode == 0, resumed.stderr
    assert trials_in(out) == 20


def test_a_second_ctrl_c_ends_run_study_at_once(tmp_path):
    """The command line's rule: a second signal abandons the running trials without waiting."""
    study, out = stuck_study(tmp_path), str(tmp_path / "stuck.h5")
    proc = start_stuck(study, out, "sleep", stop_wait=60)
    proc.send_signal(signal.SIGINT)
    time.sleep(0.5)
    signalled = time.monotonic()
    proc.send_signal(signal.SIGINT)
    stderr = stderr_at_end(proc, "no end 15 s after two SIGINTs")
    assert "KeyboardInterrupt" in stderr, stderr
    assert time.monotonic() - signalled < 4
    assert trials_in(out) == 3


@pytest.mark.parametrize("arguments, named", [
    ({"threads": -1}, "threads"),
    ({"stop_wait": math.nan}, "stop_wait"),
    ({"stop_wait": -5.0}, "stop_wait"),
    ({"stop_wait": math.inf}, "stop_wait"),
    ({"resume": True, "overwrite": True}, "resume"),
])
def test_run_studys_bad_arguments_are_value_errors_naming_them(tmp_path, arguments, named):
    study = sl.load_study(PLATE_STUDY, trials=1)
    out = tmp_path / "never.h5"
    with pytest.raises(ValueError, match=f"run_study: {named}") as err:
        sl.run_study(study, str(out), **arguments)
    assert "must" in str(err.value) or "exclude" in str(err.value)
    assert not out.exists()


def test_load_study_imports_the_studys_python_laws_files(tmp_path):
    """A study's `python_laws` key is imported by load_study itself, as the command imports it,
    and the file is recorded in the resolved configuration."""
    law_file = os.path.join(LAW_DIR, "py_leg_pid.py")
    study = tmp_path / "keyed.toml"
    study.write_text(f'extends = "{PLATE_STUDY}"\npython_laws = ["{law_file}"]\n'
                     "[controllers.py_leg_pid]\n")
    done = python("""
        import sys
        import tomllib
        import stewartlab as sl
        config = tomllib.loads(sl.load_study(sys.argv[1]).resolved_config)
        print(config["law_libraries"][sys.argv[2]]["laws"])
        """, str(study), law_file)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "['py_leg_pid']"
