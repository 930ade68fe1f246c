"""The compiled bindings (stewartlab._core): the same run through Python and through the command
line, a Python law against the same law in C++, the GIL with a study's threads, and errors as
exceptions. Run by ctest as python.bindings (python3 -m pytest)."""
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
from results_support import PLATE_STUDY, SOURCE, differences, run, trials_in

sys.path.insert(0, os.path.join(SOURCE, "examples", "python_law"))
import leg_pid  # noqa: E402  (the Python leg_pid)

MODEL = os.path.join(SOURCE, "models", "mathworks-stewart.toml")
leg_pid.register("py_leg_pid")  # once per process: a second registration is an error


@pytest.fixture(scope="module")
def model():
    return sl.load_model(MODEL)


def write_study(tmp_path, controllers, plant="task_space"):
    """A study extending the plate test study with these [controllers] tables on `plant`."""
    path = tmp_path / "study.toml"
    path.write_text(f'extends = "{PLATE_STUDY}"\ntrials = 2\ntimeseries = 2\n'
                    f'[plant]\ntype = "{plant}"\n' + textwrap.dedent(controllers))
    return str(path)


def test_run_trial_equals_the_command_lines_run_to_the_last_bit(tmp_path):
    out = str(tmp_path / "cli.h5")
    done = run("simulate", "--study", PLATE_STUDY, "--controller", "computed_torque", "--out", out)
    assert done.returncode == 0, done.stderr
    # simulate checks its run against Simbody only with --crosscheck, so it records
    # crosscheck_every = 0; the same setting here.
    study = sl.load_study(PLATE_STUDY, trials=1, timeseries=-1, controllers=["computed_torque"],
                          settings=["plant.crosscheck_every=0"])
    model = study.model
    spec = study.run
    spec.start_pose = study.trial_start_pose(0)
    plant = sl.PlatePlant(model, study.trial_conditions(0))
    sensor = sl.Sensor(study.trial_noise(0), study.trial_seed(0))
    controller = study.controllers[0]["setup"].make(model)
    result = sl.run_closed_loop(model, plant, sensor, controller, study.trajectory, spec)
    assert result.status == sl.RunStatus.ok, result.message
    with h5py.File(out, "r") as f:
        series = f["timeseries/computed_torque"]
        for name in ("q", "e", "force", "qdot_meas", "leg_length", "friction"):
            assert np.array_equal(getattr(result.log, name), series[name][0]), name
        assert np.array_equal(result.log.t, f["timeseries/t"][0])
    # The study runner from Python writes the command line's file.
    again = str(tmp_path / "python.h5")
    sl.run_study(study, again, threads=1)
    assert differences(out, again) == []


def test_trial_spec_actuators_equal_the_command_lines_run(tmp_path):
    """RunSpec.force_limit and control_delay: the actuator stage of plant.force_limit and
    plant.control_delay, for a run set up in Python alone."""
    out = str(tmp_path / "cli.h5")
    done = run("simulate", "--study", PLATE_STUDY, "--controller", "computed_torque",
               "--set", "plant.force_limit=[-300.0, 250.0]", "--set", "plant.control_delay=3",
               "--out", out)
    assert done.returncode == 0, done.stderr
    study = sl.load_study(PLATE_STUDY, trials=1, timeseries=-1, controllers=["computed_torque"])
    model, spec = study.model, study.run
    assert spec.force_limit is None and spec.control_delay == 0  # the study has neither
    spec.force_limit = (-300.0, 250.0)
    spec.control_delay = 3
    assert spec.force_limit == (-300.0, 250.0) and spec.control_delay == 3
    spec.start_pose = study.trial_start_pose(0)
    result = sl.run_closed_loop(model, sl.PlatePlant(model, study.trial_conditions(0)),
                          sl.Sensor(study.trial_noise(0), study.trial_seed(0)),
                          study.controllers[0]["setup"].make(model), study.trajectory, spec)
    assert result.status == sl.RunStatus.ok, result.message
    with h5py.File(out, "r") as f:
        assert np.all(f["runs/computed_torque/saturation_time"][0] > 0)  # the limits acted
        series = f["timeseries/computed_torque"]
        for name in ("q", "e", "force", "qdot_meas", "leg_length"):
            assert np.array_equal(getattr(result.log, name), series[name][0]), name
    assert result.log.force.max() == 250.0 and result.log.force.min() == -300.0
    # One number L is -L .. L, None no limit; anything else is a ValueError naming the key.
    spec.force_limit = 400.0
    assert spec.force_limit == (-400.0, 400.0)
    spec.force_limit = None
    assert spec.force_limit is None
    for bad in (0.0, -5.0, math.nan, (5.0, 1.0), (1.0, 2.0, 3.0), "strong", 1e300):
        with pytest.raises(ValueError, match="force_limit"):
            spec.force_limit = bad
    for bad in (-1, 10001, 2.5, True):
        with pytest.raises(ValueError, match="control_delay"):
            spec.control_delay = bad
    assert spec.force_limit is None and spec.control_delay == 3  # unchanged by the refusals


def test_python_law_equals_the_same_law_in_cpp_under_two_threads(tmp_path):
    path = write_study(tmp_path, """
        [controllers.cpp]
        law = "leg_pid"
        [controllers.python]
        law = "py_leg_pid"
        [controllers.computed_torque]
        """)
    out = str(tmp_path / "study.h5")
    report = sl.run_study(sl.load_study(path), out, threads=2)
    assert report.trials_in_file == 2
    with h5py.File(out, "r") as f:
        cpp, python = f["timeseries/cpp"], f["timeseries/python"]
        assert np.all(np.isfinite(cpp["force"][()]))
        # The same arithmetic but for the order of J's sums (NumPy's against Eigen's).
        for name in ("q", "force", "leg_length"):
            np.testing.assert_allclose(python[name][()], cpp[name][()], rtol=1e-9, atol=1e-9,
                                       err_msg=name)
        # The law's resolved parameters are recorded like a built-in law's.
        params = f["runs/python"].attrs
        assert params["law"] == "py_leg_pid"
        assert params["preload"] == pytest.approx(f["runs/cpp"].attrs["preload"])


def test_python_law_in_run_trial_and_its_failure(model):
    trajectory = sl.SinusoidTrajectory()
    trajectory.offset = model.home_pose
    spec = sl.RunSpec()
    spec.duration = 0.05
    spec.start_pose = model.home_pose
    noise = sl.VelocityNoiseSpec()

    def run_with(controller):
        return sl.run_closed_loop(model, sl.TaskSpacePlant(model), sl.Sensor(noise, 1), controller,
                            trajectory, spec)

    params = {"kp": 4e6, "ki": 1e6, "kd": 1e4, "preload": leg_pid.demo_preload(model)}
    python = run_with(leg_pid.LegPid(model, params))
    cpp = run_with(sl.make_law("leg_pid", model).make(model))
    assert python.status == sl.RunStatus.ok
    np.testing.assert_allclose(python.log.q, cpp.log.q, rtol=0, atol=1e-12)

    class Broken:
        def compute(self, measurement, reference, dt):
            raise ZeroDivisionError("no forces today")

    failed = run_with(Broken())
    assert failed.status == sl.RunStatus.error
    assert "no forces today" in failed.message


def test_errors_are_value_errors_naming_the_key(model):
    with pytest.raises(ValueError, match="'kp'"):
        sl.make_law("leg_pid", model, {"kp": -1.0})
    with pytest.raises(ValueError, match="'kq'"):
        sl.make_law("leg_pid", model, {"kq": 1.0})
    with pytest.raises(sl.InputError):
        sl.load_model(os.path.join(SOURCE, "no-such-model.toml"))


def test_a_bad_value_of_a_python_laws_parameter_names_the_key(tmp_path):
    path = write_study(tmp_path, """
        [controllers.python]
        law = "py_leg_pid"
        kp = "stiff"
        """)
    with pytest.raises(ValueError, match="kp"):
        sl.load_study(path)


def test_a_numpy_six_vector_is_a_laws_list_and_a_bad_value_names_the_key(model):
    sl.make_law("tsmc_prototype", model, {"friction_hat": np.full(6, 900.0)}).make(model)
    with pytest.raises(ValueError, match=r"'friction_hat\[2\]'"):  # read as a six-vector
        sl.make_law("tsmc_prototype", model, {"friction_hat": np.array([900.0, -1.0] + [0.0] * 4)})
    sl.make_law("tsmc_prototype", model, {"friction_hat": np.float64(900.0)})
    with pytest.raises(ValueError, match="'friction_hat'"):
        sl.make_law("tsmc_prototype", model, {"friction_hat": 2**70})
    with pytest.raises(ValueError, match="'friction_hat'"):
        sl.make_law("tsmc_prototype", model, {"friction_hat": object()})


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_kinematics_of_a_pose_that_is_not_finite_is_refused(model, bad):
    q = model.home_pose.copy()
    q[3] = bad
    for call in (lambda: sl.leg_kinematics(model, q), lambda: sl.jacobian(model, q),
                 lambda: sl.leg_lengths(model, q), lambda: sl.nominal_terms(model, q, np.zeros(6)),
                 lambda: sl.full_terms(model, sl.PlantConditions(), model.home_pose, q),
                 lambda: sl.forward_kinematics(model, np.full(6, 3.0), guess=q)):
        with pytest.raises(ValueError, match="must be finite"):
            call()


def test_registering_a_law_twice_is_an_error():
    with pytest.raises(ValueError, match='"py_leg_pid" is registered twice'):
        leg_pid.register("py_leg_pid")
    with pytest.raises(ValueError, match='"leg_pid" is registered twice'):
        leg_pid.register("leg_pid")


def test_an_unknown_law_lists_the_registered_ones(model):
    with pytest.raises(ValueError) as err:
        sl.make_law("no_such_law", model)
    for name in ("computed_torque", "leg_pid", "py_leg_pid", "tsmc_prototype"):
        assert name in str(err.value)
    assert "py_leg_pid" in sl.laws()
    assert [p["key"] for p in sl.law_info("py_leg_pid")["parameters"]] == [
        "kp", "ki", "kd", "preload"]


def test_kinematics_and_terms(model):
    q = model.home_pose + np.array([0.01, -0.02, 0.03, 0.02, -0.01, 0.015])
    kin = sl.leg_kinematics(model, q)
    assert np.array_equal(kin.length, sl.leg_lengths(model, q))
    assert np.array_equal(kin.J, sl.jacobian(model, q))
    found = sl.forward_kinematics(model, kin.length)
    np.testing.assert_allclose(found.q, q, atol=1e-10)
    nominal = sl.nominal_terms(model, q, np.zeros(6))
    # G0's Z component is the plate's weight (the model's gravity is 9.81 m/s^2 down).
    assert nominal.G0[2] == pytest.approx(model.plate.mass * 9.81, rel=1e-12)
    full = sl.full_terms(model, sl.PlantConditions(), q, np.zeros(6))
    assert np.allclose(full.M, full.M.T) and np.all(np.linalg.eigvalsh(full.M) > 0)
    # The Simbody plant's static forces hold it at rest.
    plant = sl.SimbodyPlant(model)
    plant.reset(q, np.zeros(6))
    plant.set_actuator_forces(plant.static_forces(q))
    plant.advance_to(0.05)
    np.testing.assert_allclose(plant.state.q, q, atol=1e-6)
    np.testing.assert_allclose(plant.task_inertia(q), full.M, rtol=1e-6, atol=1e-6)
    with pytest.raises(sl.KinematicsError):
        sl.forward_kinematics(model, np.full(6, 100.0))


def test_ctrl_c_stops_run_study_keeping_its_finished_trials(tmp_path):
    """SIGINT to a Python process inside run_study: KeyboardInterrupt once the running trials
    are done, and the file holds the finished trials, which --resume completes."""
    out = tmp_path / "stopped.h5"
    path = tmp_path / "long.toml"  # trials of about 0.1 s: a stop lands mid-study
    path.write_text(f'extends = "{PLATE_STUDY}"\ntrials = 40\ntimeseries = 0\n'
                    '[run]\nduration = 5.0\n')
    script = textwrap.dedent(f"""
        import stewartlab as sl
        sl.run_study(sl.load_study({str(path)!r}), {str(out)!r}, threads=1)
    """)
    proc = subprocess.Popen([sys.executable, "-c", script], stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and trials_in(out) < 2:
        assert proc.poll() is None, proc.stderr.read()
        time.sleep(0.2)
    proc.send_signal(signal.SIGINT)
    _, stderr = proc.communicate(timeout=120)
    assert proc.returncode != 0 and "KeyboardInterrupt" in stderr, stderr
    finished = trials_in(out)
    assert 2 <= finished < 40
    done = run("study", str(path), "--out", str(out), "--resume", "--quiet")
    assert done.returncode == 0, done.stderr
    assert trials_in(out) == 40

