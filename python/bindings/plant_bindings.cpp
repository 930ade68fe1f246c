// The plants (Simbody closed chain, task-space, plate alone) with their conditions, and the
// sensor. Integration runs with the GIL released. A plant keeps its model alive.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "stewartlab/plant/plate_plant.hpp"
#include "stewartlab/plant/sensor.hpp"
#include "stewartlab/plant/simbody_plant.hpp"
#include "stewartlab/plant/task_space_plant.hpp"

namespace py = pybind11;

namespace stewartlab::python {

namespace {

void bind_conditions(py::module_& m) {
  py::class_<ActuatorFriction>(m, "ActuatorFriction",
                               "Friction at each prismatic joint: Coulomb (tanh-smoothed when "
                               "smoothing_velocity > 0) plus viscous.")
      .def(py::init<>())
      .def_readwrite("coulomb", &ActuatorFriction::coulomb, "N per leg")
      .def_readwrite("viscous", &ActuatorFriction::viscous, "N s/m per leg")
      .def_readwrite("smoothing_velocity", &ActuatorFriction::smoothing_velocity, "m/s")
      .def("force", &ActuatorFriction::force, py::arg("leg_rate"),
           "Friction force on each leg (N, positive extends) at these leg rates (m/s).");
  py::class_<ForcePulse>(m, "ForcePulse", "External leg forces for start <= t < end.")
      .def(py::init<>())
      .def_readwrite("magnitude", &ForcePulse::magnitude, "N per leg, positive extends")
      .def_readwrite("start", &ForcePulse::start, "s")
      .def_readwrite("end", &ForcePulse::end, "s")
      .def("force", &ForcePulse::force, py::arg("t"), "The pulse's leg forces (N) at time t.");
  py::class_<Payload>(m, "Payload", "A rigid payload fixed to the plate.")
      .def(py::init<>())
      .def_readwrite("mass", &Payload::mass, "kg")
      .def_readwrite("com_offset", &Payload::com_offset, "m, mass centre in the plate frame")
      .def_readwrite("inertia", &Payload::inertia, "kg m^2, 3 x 3 about its mass centre");
  py::class_<PlantConditions>(m, "PlantConditions",
                              "What the plant has and the controller does not know: friction, "
                              "disturbance pulse, payload, leg mass scale.")
      .def(py::init<>())
      .def_readwrite("friction", &PlantConditions::friction, "ActuatorFriction")
      .def_readwrite("disturbance", &PlantConditions::disturbance, "ForcePulse")
      .def_readwrite("payload", &PlantConditions::payload, "Payload")
      .def_readwrite("leg_mass_scale", &PlantConditions::leg_mass_scale,
                     "per leg: multiplies its parts' mass and inertia");
}

void bind_plant_interface(py::module_& m) {
  py::class_<PlantState>(m, "PlantState", "A plant's true state at its current time.")
      .def(py::init<>())
      .def_readwrite("t", &PlantState::t, "s")
      .def_readwrite("q", &PlantState::q, "task pose (m, rad)")
      .def_readwrite("q_dot", &PlantState::q_dot, "task rates (m/s, rad/s)")
      .def_readwrite("leg_length", &PlantState::leg_length, "m")
      .def_readwrite("leg_rate", &PlantState::leg_rate, "m/s")
      .def_readwrite("actuator_force", &PlantState::actuator_force, "N, the held command")
      .def_readwrite("friction_force", &PlantState::friction_force, "N, on the legs")
      .def_readwrite("disturbance_force", &PlantState::disturbance_force, "N, on the legs")
      .def_readwrite("constraint_error", &PlantState::constraint_error,
                     "m, largest loop-closure error")
      .def_readwrite("energy", &PlantState::energy, "J, kinetic + gravitational potential");
  py::class_<Plant>(m, "Plant",
                    "A plant: reset to a state, given forces held until the next call, advanced "
                    "in time.")
      .def("reset", &Plant::reset, py::arg("q"), py::arg("q_dot"),
           py::call_guard<py::gil_scoped_release>(),
           "Places the plant at pose q with rates q_dot at t = 0, forces zero; raises "
           "KinematicsError outside the workspace.")
      .def("set_actuator_forces", &Plant::set_actuator_forces, py::arg("f"),
           "Leg forces (N, positive extends), held until the next call.")
      .def("advance_to", &Plant::advance_to, py::arg("t"),
           py::call_guard<py::gil_scoped_release>(),
           "Integrates to time t >= state.t (s); raises RuntimeError when integration fails.")
      .def_property_readonly(
          "state", [](const Plant& p) { return p.state(); }, "PlantState (a copy)");
}

void bind_plant_kinds(py::module_& m) {
  py::enum_<IntegratorKind>(m, "IntegratorKind", "Simbody integrators.")
      .value("runge_kutta_2", IntegratorKind::runge_kutta_2)
      .value("runge_kutta_3", IntegratorKind::runge_kutta_3)
      .value("runge_kutta_merson", IntegratorKind::runge_kutta_merson)
      .value("semi_explicit_euler_2", IntegratorKind::semi_explicit_euler_2)
      .value("verlet", IntegratorKind::verlet);
  m.def("parse_integrator_kind", &parse_integrator_kind, py::arg("name"),
        "IntegratorKind from a study file's name (rk2, rk3, rk_merson, semi_explicit_euler2, "
        "verlet); InputError otherwise.");
  py::class_<IntegratorSpec>(m, "IntegratorSpec", "The Simbody plant's integrator.")
      .def(py::init<>())
      .def_readwrite("kind", &IntegratorSpec::kind, "IntegratorKind")
      .def_readwrite("fixed_step", &IntegratorSpec::fixed_step,
                     "s; 0 (default): error-controlled steps, none longer than one advance_to "
                     "interval; > 0: fixed steps")
      .def_readwrite("accuracy", &IntegratorSpec::accuracy, "relative accuracy")
      .def_readwrite("constraint_tolerance", &IntegratorSpec::constraint_tolerance, "m");
  py::class_<SimbodyPlant, Plant>(m, "SimbodyPlant",
                                  "The faithful plant: the closed-chain Simbody model.")
      .def(py::init<const PlatformModel&, const PlantConditions&, const IntegratorSpec&>(),
           py::arg("model"), py::arg("conditions") = PlantConditions{},
           py::arg("integrator") = IntegratorSpec{}, py::keep_alive<1, 2>())
      .def("static_forces", &SimbodyPlant::static_forces, py::arg("q"),
           py::call_guard<py::gil_scoped_release>(),
           "Leg forces (N) holding the whole plant (legs, payload) at rest at q.")
      .def("task_inertia", &SimbodyPlant::task_inertia, py::arg("q"),
           py::call_guard<py::gil_scoped_release>(),
           "The closed chain's 6 x 6 inertia in task coordinates at q (legs included).");
  py::class_<TaskSpacePlantOptions>(m, "TaskSpacePlantOptions", "Per-step error tolerances.")
      .def(py::init<>())
      .def_readwrite("absolute_tolerance", &TaskSpacePlantOptions::absolute_tolerance,
                     "m, rad, m/s, rad/s")
      .def_readwrite("relative_tolerance", &TaskSpacePlantOptions::relative_tolerance, "1");
  py::class_<TaskSpacePlant, Plant>(m, "TaskSpacePlant",
                                    "The fast exact plant: the whole platform in task "
                                    "coordinates (Dormand-Prince 5(4)).")
      .def(py::init<const PlatformModel&, const PlantConditions&, const TaskSpacePlantOptions&>(),
           py::arg("model"), py::arg("conditions") = PlantConditions{},
           py::arg("options") = TaskSpacePlantOptions{}, py::keep_alive<1, 2>());
  py::class_<PlatePlantOptions>(m, "PlatePlantOptions", "Per-step error tolerances.")
      .def(py::init<>())
      .def_readwrite("absolute_tolerance", &PlatePlantOptions::absolute_tolerance,
                     "m, rad, m/s, rad/s")
      .def_readwrite("relative_tolerance", &PlatePlantOptions::relative_tolerance, "1");
  py::class_<PlatePlant, Plant>(m, "PlatePlant",
                                "The nominal plant: the plate alone (no legs, no payload).")
      .def(py::init<const PlatformModel&, const PlantConditions&, const PlatePlantOptions&>(),
           py::arg("model"), py::arg("conditions") = PlantConditions{},
           py::arg("options") = PlatePlantOptions{}, py::keep_alive<1, 2>())
      .def("acceleration", &PlatePlant::acceleration, py::arg("t"), py::arg("q"),
           py::arg("q_dot"), "Task accelerations at (t, q, q_dot) under the held forces.");
}

void bind_sensor(py::module_& m) {
  py::class_<Measurement>(m, "Measurement", "What a controller sees.")
      .def(py::init<>())
      .def_readwrite("t", &Measurement::t, "s")
      .def_readwrite("q", &Measurement::q, "measured pose q' (m, rad)")
      .def_readwrite("q_dot", &Measurement::q_dot, "measured task rates q_dot' (with noise)");
  py::class_<VelocityNoiseSpec>(m, "VelocityNoiseSpec", "The sensor's noise.")
      .def(py::init<>())
      .def_readwrite("power", &VelocityNoiseSpec::power,
                     "band-limited white noise power per axis ((m/s)^2 s, (rad/s)^2 s)")
      .def_readwrite("sample_time", &VelocityNoiseSpec::sample_time, "s, each sample held")
      .def_readwrite("rate_bias", &VelocityNoiseSpec::rate_bias, "added to the rates")
      .def_readwrite("pose_noise_std", &VelocityNoiseSpec::pose_noise_std,
                     "Gaussian pose error per axis (m, rad)");
  py::class_<Sensor>(m, "Sensor", "Sensing with seeded noise (one sensor per run).")
      .def(py::init<const VelocityNoiseSpec&, std::uint64_t>(), py::arg("spec"), py::arg("seed"))
      .def("measure", &Sensor::measure, py::arg("state"),
           "The Measurement of a PlantState (times must not go backwards).")
      .def("noise_at", &Sensor::noise_at, py::arg("t"), "The rate noise at time t.");
}

}  // namespace

void bind_plants(py::module_& m) {
  bind_conditions(m);
  bind_plant_interface(m);
  bind_plant_kinds(m);
  bind_sensor(m);
}

}  // namespace stewartlab::python
