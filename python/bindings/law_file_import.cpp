#include "law_file_import.hpp"

#include <pybind11/pybind11.h>

#include <filesystem>

#include "stewartlab/error.hpp"

namespace py = pybind11;

namespace stewartlab::python {

void import_python_law_file(const std::string& path) {
  py::gil_scoped_acquire gil;
  try {
    const std::filesystem::path file(path);
    const py::module_ sys = py::module_::import("sys");
    const py::str directory(file.parent_path().string());
    if (!sys.attr("path").contains(directory)) sys.attr("path").attr("insert")(0, directory);
    const py::module_ util = py::module_::import("importlib.util");
    const py::str name(file.stem().string());
    const py::object spec = util.attr("spec_from_file_location")(name, path);
    if (spec.is_none()) throw InputError("Python law file " + path + ": not a Python file");
    const py::object module = util.attr("module_from_spec")(spec);
    sys.attr("modules")[name] = module;
    spec.attr("loader").attr("exec_module")(module);
  } catch (py::error_already_set& err) {
    throw InputError("Python law file " + path + ": importing it failed: " + err.what());
  }
}

}  // namespace stewartlab::python
