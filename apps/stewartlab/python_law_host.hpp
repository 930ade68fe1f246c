#pragma once
// Python laws in the stewartlab command (--python-law FILE.py, a study's `python_laws`): with
// the Python bindings built, an interpreter embedded in the command (python_law_host.cpp);
// without, none (python_law_host_none.cpp), and a Python law file is refused saying so.
namespace stewartlab::cli {

// Makes the law registry's Python law files loadable (laws/law_libraries.hpp): the interpreter
// starts at the first one. Called once, first thing.
void install_python_law_loader();

}  // namespace stewartlab::cli
