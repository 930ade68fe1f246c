#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "stewartlab/error.hpp"

namespace py = pybind11;

namespace stewartlab::python {

void bind_core(py::module_& m) {
  m.doc() =
      "stewartlab's C++ library: models, kinematics, dynamics terms, plants, sensor, control "
      "laws (built-in and Python ones, through one registry), trials and studies. Vectors are "
      "NumPy arrays: task vectors [X, Y, Z, alpha, beta, gamma] (m, rad), leg vectors by leg.";
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<KinematicsError>(m, "KinematicsError", PyExc_RuntimeError);
  bind_model(m);
  bind_plants(m);
  bind_dynamics_terms(m);
  bind_laws(m);
  bind_closed_loop(m);
  bind_studies(m);
  bind_search(m);
}

}  // namespace stewartlab::python
