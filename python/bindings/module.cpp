// stewartlab._core: the C++ library for Python (core.cpp). Errors cross as exceptions with the
// library's messages: InputError (bad input, naming the key) as stewartlab.InputError, a
// ValueError; KinematicsError as stewartlab.KinematicsError, a RuntimeError. A study's
// `python_laws` files are imported into this interpreter.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "law_file_import.hpp"
#include "stewartlab/laws/law_libraries.hpp"

PYBIND11_MODULE(_core, m) {
  stewartlab::python::bind_core(m);
  stewartlab::set_python_law_loader(stewartlab::python::import_python_law_file);
}
