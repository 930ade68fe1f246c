// stewartlab._core: the C++ library for Python. Errors cross as exceptions with the library's
// messages: InputError (bad input, naming the key) as stewartlab.InputError, a ValueError;
// KinematicsError as stewartlab.KinematicsError, a RuntimeError.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "stewartlab/error.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  m.doc() =
      "stewartlab's C++ library: models, kinematics, dynamics terms, plants, sensor, control "
      "laws (built-in and Python ones, through one registry), trials and studies. Vectors are "
      "NumPy arrays: task vectors [X, Y, Z, alpha, beta, gamma] (m, rad), leg vectors by leg.";
  py::register_exception<stewartlab::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<stewartlab::KinematicsError>(m, "KinematicsError", PyExc_RuntimeError);
  stewartlab::python::bind_model(m);
  stewartlab::python::bind_plants(m);
  stewartlab::python::bind_dynamics_terms(m);
  stewartlab::python::bind_laws(m);
  stewartlab::python::bind_trials(m);
  stewartlab::python::bind_studies(m);
}
