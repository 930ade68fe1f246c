// The platform model, its kinematics (legs, J, forward kinematics) and its dynamics terms in task
// space: the plate's nominal M0, C0, G0 and the whole platform's M, C, G.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "conversions.hpp"
#include "stewartlab/geometry/forward_kinematics.hpp"
#include "stewartlab/geometry/leg_kinematics.hpp"
#include "stewartlab/nominal/nominal_terms.hpp"
#include "stewartlab/parsers/model_file.hpp"
#include "stewartlab/plant/task_space_terms.hpp"

namespace py = pybind11;

namespace stewartlab::python {

namespace {

void bind_model_types(py::module_& m) {
  py::class_<RigidBody>(m, "RigidBody", "Mass properties of a rigid body about its mass centre.")
      .def_readonly("mass", &RigidBody::mass, "kg")
      .def_readonly("inertia", &RigidBody::inertia, "kg m^2, 3 x 3, about the mass centre");
  py::class_<LegPart>(m, "LegPart", "One part of a leg, a slender body along the leg axis.")
      .def_readonly("mass", &LegPart::mass, "kg")
      .def_readonly("inertia_transverse", &LegPart::inertia_transverse, "kg m^2")
      .def_readonly("inertia_axial", &LegPart::inertia_axial, "kg m^2")
      .def_readonly("length", &LegPart::length, "m, extent along the leg axis")
      .def_readonly("com_from_joint", &LegPart::com_from_joint,
                    "m, mass centre from its own joint along the leg axis");
  py::class_<PlatformModel>(m, "PlatformModel",
                            "A Stewart platform (geometry, masses, limits), immutable; from "
                            "load_model().")
      .def_readonly("name", &PlatformModel::name, "the model's name")
      .def_readonly("source", &PlatformModel::source, "the file it was loaded from")
      .def_readonly("gravity", &PlatformModel::gravity, "m/s^2, base frame")
      .def_property_readonly(
          "base_points", [](const PlatformModel& p) { return rows(p.base_points); },
          "m, 6 x 3: the base joints b_i in the base frame")
      .def_property_readonly(
          "top_points", [](const PlatformModel& p) { return rows(p.top_points); },
          "m, 6 x 3: the top joints a_i in the plate frame")
      .def_readonly("home_pose", &PlatformModel::home_pose, "task pose q at home (m, rad)")
      .def_readonly("plate", &PlatformModel::plate, "the top plate's RigidBody")
      .def_readonly("lower_leg", &PlatformModel::lower_leg, "the lower leg part (LegPart)")
      .def_readonly("upper_leg", &PlatformModel::upper_leg, "the upper leg part (LegPart)")
      .def_readonly("stroke_min", &PlatformModel::stroke_min, "m, shortest leg length")
      .def_readonly("stroke_max", &PlatformModel::stroke_max, "m, longest leg length")
      .def("__repr__", [](const PlatformModel& p) {
        return "<PlatformModel '" + p.name + "' from " + p.source + ">";
      });
  m.def("load_model", &load_platform_model, py::arg("path"),
        "Loads a PlatformModel from a TOML model file (models/mathworks-stewart.toml documents "
        "the keys); bad input raises InputError (a ValueError) naming file and key.");
}

void bind_kinematics(py::module_& m) {
  py::class_<LegKinematics>(m, "LegKinematics", "Inverse kinematics of the legs at one pose.")
      .def_readonly("R", &LegKinematics::R, "3 x 3 plate rotation, body to world")
      .def_property_readonly(
          "top_world", [](const LegKinematics& k) { return rows(k.top_world); },
          "m, 6 x 3: R a_i, the top points from the plate centre in world axes")
      .def_property_readonly(
          "vector", [](const LegKinematics& k) { return rows(k.vector); },
          "m, 6 x 3: d_i = p + R a_i - b_i, base point to top point")
      .def_property_readonly(
          "axis", [](const LegKinematics& k) { return rows(k.axis); }, "6 x 3 unit leg axes")
      .def_readonly("length", &LegKinematics::length, "m, the six leg lengths")
      .def_readonly("J", &LegKinematics::J, "6 x 6 leg Jacobian, l_dot = J q_dot");
  m.def(
      "leg_kinematics",
      [](const PlatformModel& model, const Vec6& q) {
        LegKinematics out;
        leg_kinematics(model, finite(q, "q"), out);
        return out;
      },
      py::arg("model"), py::arg("q"),
      "LegKinematics (lengths, axes, J) at pose q = [X, Y, Z, alpha, beta, gamma].");
  m.def(
      "leg_lengths",
      [](const PlatformModel& model, const Vec6& q) { return leg_lengths(model, finite(q, "q")); },
      py::arg("model"), py::arg("q"), "Leg lengths (m) at q.");
  m.def(
      "jacobian",
      [](const PlatformModel& model, const Vec6& q) { return jacobian(model, finite(q, "q")); },
      py::arg("model"), py::arg("q"), "The 6 x 6 leg Jacobian J at q (l_dot = J q_dot).");
  m.def("condition_number", &condition_number, py::arg("J"),
        "2-norm condition number of J (inf when singular).");

  py::class_<ForwardKinematicsResult>(m, "ForwardKinematicsResult",
                                      "The pose found by forward kinematics.")
      .def_readonly("q", &ForwardKinematicsResult::q, "the pose (m, rad)")
      .def_readonly("iterations", &ForwardKinematicsResult::iterations, "Newton iterations")
      .def_readonly("residual", &ForwardKinematicsResult::residual,
                    "m, max |l_i(q) - lengths_i| at q");
  m.def(
      "forward_kinematics",
      [](const PlatformModel& model, const Vec6& lengths, std::optional<Vec6> guess,
         double tolerance, int max_iterations) {
        ForwardKinematicsOptions options;
        options.tolerance = tolerance;
        options.max_iterations = max_iterations;
        return forward_kinematics(model, finite(lengths, "lengths"),
                                  finite(guess.value_or(model.home_pose), "guess"), options);
      },
      py::arg("model"), py::arg("lengths"), py::arg("guess") = py::none(),
      py::arg("tolerance") = ForwardKinematicsOptions{}.tolerance,
      py::arg("max_iterations") = ForwardKinematicsOptions{}.max_iterations,
      "The pose with these leg lengths (m), by Newton's method from `guess` (default: home). "
      "Raises KinematicsError outside the stroke, at a singularity or without convergence.");
}

void bind_terms(py::module_& m) {
  py::class_<NominalTerms>(m, "NominalTerms", "The plate's task-space model M0, C0, G0 and J.")
      .def_readonly("M0", &NominalTerms::M0, "6 x 6 task-space inertia")
      .def_readonly("C0", &NominalTerms::C0, "6 x 6 Coriolis matrix (C0 q_dot: velocity force)")
      .def_readonly("G0", &NominalTerms::G0, "gravity force, N and N m")
      .def_readonly("J", &NominalTerms::J, "6 x 6 leg Jacobian");
  m.def(
      "nominal_terms",
      [](const PlatformModel& model, const Vec6& q, const Vec6& q_dot) {
        NominalTerms out;
        nominal_terms(model, finite(q, "q"), finite(q_dot, "q_dot"), out);
        return out;
      },
      py::arg("model"), py::arg("q"), py::arg("q_dot"),
      "The nominal model (the plate alone) at (q, q_dot): M0 q_ddot + C0 q_dot + G0 = J^T f.");
  py::class_<FullTerms>(m, "FullTerms", "The whole platform's task-space model M, C, G and J.")
      .def_readonly("M", &FullTerms::M, "6 x 6 task-space inertia, legs and payload included")
      .def_readonly("C", &FullTerms::C, "6 x 6 Coriolis matrix")
      .def_readonly("G", &FullTerms::G, "gravity force, N and N m")
      .def_readonly("J", &FullTerms::J, "6 x 6 leg Jacobian")
      .def_readonly("energy", &FullTerms::energy, "J, kinetic plus gravitational potential");
  m.def(
      "full_terms",
      [](const PlatformModel& model, const PlantConditions& conditions, const Vec6& q,
         const Vec6& q_dot) {
        FullTerms out;
        full_terms(model, conditions, finite(q, "q"), finite(q_dot, "q_dot"), out);
        return out;
      },
      py::arg("model"), py::arg("conditions"), py::arg("q"), py::arg("q_dot"),
      "The whole platform's model at (q, q_dot) with the conditions' leg mass scale and "
      "payload: M q_ddot + C q_dot + G = J^T (f + f_friction + f_d).");
}

}  // namespace

void bind_model(py::module_& m) {
  bind_model_types(m);
  bind_kinematics(m);
}

void bind_dynamics_terms(py::module_& m) { bind_terms(m); }

}  // namespace stewartlab::python
