// The command's embedded interpreter. Its module stewartlab._core is this program's own
// bindings (an embedded module, put in sys.modules before the package is imported), not the
// package's compiled _core.so, which holds a library of its own: so a file's register_law puts
// its law into this program's registry, beside the built-in laws and the plugins'.
//
// The GIL. Once the interpreter has started, the thread that started it gives the GIL up for
// good; every Python law call takes it (python/bindings/python_law.hpp), so study threads run
// Python one at a time, and MPI ranks, one interpreter each, in parallel. The interpreter is
// never finalized: the law registry, destroyed after main, still holds Python objects (which
// python_law.cpp releases under the GIL while the interpreter is initialized).
#include "python_law_host.hpp"

#include <pybind11/embed.h>

#include <mutex>

#include "bindings.hpp"
#include "law_file_import.hpp"
#include "stewartlab/laws/law_libraries.hpp"

namespace py = pybind11;

PYBIND11_EMBEDDED_MODULE(_stewartlab_command_core, m) { stewartlab::python::bind_core(m); }

namespace stewartlab::cli {

namespace {

void start_interpreter() {
  // No Python signal handlers: Ctrl-C and SIGTERM stay the command's (study_output.hpp).
  py::initialize_interpreter(false);
  {
    const py::module_ sys = py::module_::import("sys");
    sys.attr("path").attr("insert")(0, STEWARTLAB_PYTHON_PACKAGE_DIR);
    sys.attr("modules")["stewartlab._core"] = py::module_::import("_stewartlab_command_core");
    py::module_::import("stewartlab");
  }
  PyEval_SaveThread();
}

void load_python_law_file(const std::string& path) {
  static std::once_flag started;
  std::call_once(started, start_interpreter);
  python::import_python_law_file(path);
}

}  // namespace

void install_python_law_loader() { set_python_law_loader(load_python_law_file); }

}  // namespace stewartlab::cli
