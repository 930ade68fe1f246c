#pragma once
// Importing a Python law file (a study's `python_laws`, `stewartlab study --python-law`): the
// file runs as a module named after it, with its directory on sys.path (so that it imports its
// neighbours as a script would), and registers its laws by calling stewartlab.register_law.
#include <string>

namespace stewartlab::python {

// Takes the GIL (the interpreter must be running). Throws InputError naming the file and the
// Python error when the import raises.
void import_python_law_file(const std::string& path);

}  // namespace stewartlab::python
