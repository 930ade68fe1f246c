// Reference trajectories, one closed-loop run (run_closed_loop) with its log and metrics.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "bindings.hpp"
#include "conversions.hpp"
#include "python_law.hpp"
#include "stewartlab/config/value_bounds.hpp"
#include "stewartlab/error.hpp"
#include "stewartlab/sim/closed_loop.hpp"

namespace py = pybind11;

namespace stewartlab::python {

namespace {

void bind_trajectories(py::module_& m) {
  py::class_<Trajectory, std::shared_ptr<Trajectory>>(m, "Trajectory",
                                                      "A reference q^d(t) with derivatives.")
      .def("at", &Trajectory::at, py::arg("t"), "The Reference at time t (s).");
  py::class_<SinusoidTrajectory, Trajectory, std::shared_ptr<SinusoidTrajectory>>(
      m, "SinusoidTrajectory", "Per axis: offset + amplitude sin(frequency t + phase).")
      .def(py::init<>())
      .def_readwrite("offset", &SinusoidTrajectory::offset, "m, rad")
      .def_readwrite("amplitude", &SinusoidTrajectory::amplitude, "m, rad")
      .def_readwrite("frequency", &SinusoidTrajectory::frequency, "rad/s")
      .def_readwrite("phase", &SinusoidTrajectory::phase, "rad");
  py::class_<PointToPointTrajectory, Trajectory, std::shared_ptr<PointToPointTrajectory>>(
      m, "PointToPointTrajectory", "A quintic move from start to goal between t0 and t1.")
      .def(py::init<>())
      .def_readwrite("start", &PointToPointTrajectory::start, "m, rad")
      .def_readwrite("goal", &PointToPointTrajectory::goal, "m, rad")
      .def_readwrite("t0", &PointToPointTrajectory::t0, "s")
      .def_readwrite("t1", &PointToPointTrajectory::t1, "s");
}

// The actuator stage (plant/actuator_stage.hpp) as a study file's plant.force_limit and
// plant.control_delay, checked as the study reader checks them.
py::object force_limit(const RunSpec& spec) {
  const ActuatorSpec& a = spec.actuators;
  if (std::isinf(a.force_min) && std::isinf(a.force_max)) return py::none();
  return py::make_tuple(a.force_min, a.force_max);
}

void set_force_limit(RunSpec& spec, py::handle value) {
  constexpr double kNone = std::numeric_limits<double>::infinity();
  double low = -kNone, high = kNone;
  bool ok = true;
  if (value.is_none()) {
    // no limit
  } else if (is_number(value)) {
    high = value.cast<double>();
    low = -high;
  } else if (py::isinstance<py::sequence>(value) && !py::isinstance<py::str>(value) &&
             py::len(value) == 2 && is_number(value[py::int_(0)]) &&
             is_number(value[py::int_(1)])) {
    low = value[py::int_(0)].cast<double>();
    high = value[py::int_(1)].cast<double>();
  } else {
    ok = false;
  }
  if (!value.is_none()) {
    ok = ok && low < high && std::abs(low) <= kMaxForce && std::abs(high) <= kMaxForce;
  }
  if (!ok) {
    std::ostringstream msg;
    msg << "RunSpec.force_limit: must be None (no limit), one force L > 0 (N: the limits "
           "-L .. L) or (min, max) with min < max, each at most "
        << kMaxForce << " N in magnitude, got " << py::repr(value).cast<std::string>();
    throw InputError(msg.str());
  }
  spec.actuators.force_min = low;
  spec.actuators.force_max = high;
}

void set_control_delay(RunSpec& spec, py::handle value) {
  long long delay = -1;  // refused unless a whole number in range
  if (!py::isinstance<py::bool_>(value) && PyIndex_Check(value.ptr())) {
    const auto index = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
    int overflow = 0;
    if (index) delay = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
    if (!index || overflow != 0) {
      PyErr_Clear();
      delay = -1;
    }
  }
  if (delay < 0 || delay > kMaxControlDelay) {
    throw InputError("RunSpec.control_delay: must be a whole number of control periods, 0 .. " +
                     std::to_string(kMaxControlDelay) + ", got " +
                     py::repr(value).cast<std::string>());
  }
  spec.actuators.delay = static_cast<int>(delay);
}

void bind_specs(py::module_& m) {
  py::class_<MetricsSpec>(m, "MetricsSpec", "How a run's metrics are taken.")
      .def(py::init<>())
      .def_readwrite("duration", &MetricsSpec::duration, "s, T")
      .def_readwrite("settling_band", &MetricsSpec::settling_band, "m, rad per axis")
      .def_readwrite("disturbance_start", &MetricsSpec::disturbance_start, "s, NaN if none")
      .def_readwrite("final_window", &MetricsSpec::final_window, "s, [T - window, T]");
  py::class_<FaultLimits>(m, "FaultLimits", "Limits that end a run early.")
      .def(py::init<>())
      .def_readwrite("max_constraint_error", &FaultLimits::max_constraint_error, "m")
      .def_readwrite("max_condition_number", &FaultLimits::max_condition_number,
                     "largest condition number of J before a run is singular");
  py::class_<RunSpec>(m, "RunSpec", "One run's duration, control rate, log and start.")
      .def(py::init<>())
      .def_readwrite("duration", &RunSpec::duration, "s")
      .def_readwrite("control_rate", &RunSpec::control_rate, "Hz")
      .def_readwrite("log_every", &RunSpec::log_every, "control periods per log sample; 0: none")
      .def_readwrite("start_pose", &RunSpec::start_pose, "true pose at t = 0 (m, rad)")
      .def_readwrite("start_rate", &RunSpec::start_rate, "m/s, rad/s")
      .def_readwrite("metrics", &RunSpec::metrics, "MetricsSpec")
      .def_readwrite("limits", &RunSpec::limits, "FaultLimits")
      .def_property("force_limit", &force_limit, &set_force_limit,
                    "N: the actuators' force range, as plant.force_limit: (min, max), set as "
                    "one force L (-L .. L) or a pair; None: no limit")
      .def_property(
          "control_delay", [](const RunSpec& s) { return s.actuators.delay; },
          &set_control_delay,
          "control periods from a command to the force it becomes, as plant.control_delay "
          "(0 .. 10000)");
}

void bind_results(py::module_& m) {
  py::enum_<RunStatus>(m, "RunStatus", "How a run ended (the results file's int8 values).")
      .value("ok", RunStatus::ok)
      .value("diverged", RunStatus::diverged)
      .value("singular", RunStatus::singular)
      .value("stroke_limit", RunStatus::stroke_limit)
      .value("error", RunStatus::error);
  py::class_<Metrics>(m, "Metrics", "A run's metrics (true errors e = q - q^d).")
      .def_readonly("itse", &Metrics::itse, "int t e^2 dt per axis: m^2 s, rad^2 s")
      .def_readonly("iae", &Metrics::iae, "int |e| dt: m s, rad s")
      .def_readonly("rms_error", &Metrics::rms_error, "m, rad")
      .def_readonly("max_abs_error_final", &Metrics::max_abs_error_final, "over the final window")
      .def_readonly("settling_time", &Metrics::settling_time, "s (NaN: never)")
      .def_readonly("recovery_time", &Metrics::recovery_time, "s after the disturbance (NaN)")
      .def_readonly("rms_force", &Metrics::rms_force, "N per leg")
      .def_readonly("peak_force", &Metrics::peak_force, "N per leg")
      .def_readonly("chattering", &Metrics::chattering, "N, total variation per leg")
      .def_readonly("s_initial", &Metrics::s_initial, "||s(0)||")
      .def_readonly("s_bound_final", &Metrics::s_bound_final, "max ||s|| over the final window")
      .def_readonly("e_bound_final", &Metrics::e_bound_final, "max |e'_i| there")
      .def_readonly("e_dot_bound_final", &Metrics::e_dot_bound_final, "max |e_dot'_i| there")
      .def_readonly("duration", &Metrics::duration, "s actually simulated");
  auto samples = [](std::vector<Vec6> SignalLog::*member) {
    return [member](const SignalLog& log) { return rows(log.*member); };
  };
  py::class_<SignalLog>(m, "SignalLog",
                        "A run's signals at the log rate: n x 6 arrays (n arrays for scalars), "
                        "named as the results file's datasets.")
      .def_readonly("t", &SignalLog::t, "s")
      .def_property_readonly("q", samples(&SignalLog::q), "true pose (m, rad)")
      .def_property_readonly("q_des", samples(&SignalLog::q_des), "reference pose")
      .def_property_readonly("e", samples(&SignalLog::e), "true error q - q_des")
      .def_property_readonly("qdot_meas", samples(&SignalLog::qdot_meas), "measured rates")
      .def_property_readonly("force", samples(&SignalLog::force), "N, actuator forces")
      .def_property_readonly("s", samples(&SignalLog::s), "the law's generalized error")
      .def_property_readonly("leg_length", samples(&SignalLog::leg_length), "m")
      .def_property_readonly("friction", samples(&SignalLog::friction), "N on the legs")
      .def_readonly("constraint_error", &SignalLog::constraint_error, "m")
      .def_readonly("energy", &SignalLog::energy, "J")
      .def("__len__", &SignalLog::size);
  py::class_<RunResult>(m, "RunResult", "One run's outcome.")
      .def_readonly("status", &RunResult::status, "RunStatus")
      .def_readonly("message", &RunResult::message, "why the run ended early, if it did")
      .def_readonly("metrics", &RunResult::metrics, "Metrics")
      .def_readonly("log", &RunResult::log, "SignalLog")
      .def_readonly("wall_time", &RunResult::wall_time, "s");
}

RunResult run_trial_binding(const PlatformModel& model, Plant& plant, Sensor& sensor,
                              py::object controller, const Trajectory& trajectory,
                              const RunSpec& spec) {
  // A C++ controller (Law.make()) as it is; any other object as a Python law.
  std::optional<PythonController> adapter;
  Controller* law = nullptr;
  if (py::isinstance<Controller>(controller)) {
    law = &controller.cast<Controller&>();
  } else {
    law = &adapter.emplace(controller, py::str(py::type::of(controller).attr("__name__")));
  }
  py::gil_scoped_release release;
  return run_closed_loop(model, plant, sensor, *law, trajectory, spec);
}

}  // namespace

void bind_closed_loop(py::module_& m) {
  bind_trajectories(m);
  bind_specs(m);
  bind_results(m);
  m.def("run_closed_loop", &run_trial_binding, py::arg("model"), py::arg("plant"),
        py::arg("sensor"), py::arg("controller"), py::arg("trajectory"), py::arg("spec"),
        "One closed-loop run: plant + sensor + controller (a Controller from Law.make(), or a "
        "Python object with compute(measurement, reference, dt) and optionally reset(t0)) with "
        "a zero-order hold at spec.control_rate; returns its RunResult. Runs without the GIL "
        "(a Python controller takes it for each call). A run that fails, in the plant or in the "
        "controller, ends with status error and the message; a spec beyond what a run can do "
        "raises ValueError.");
}

}  // namespace stewartlab::python
