// `stewartlab export F.h5 --csv DIR`: the results file's tidy tables as CSV. The tables are the
// Python package's (python/stewartlab/export.py on stewartlab.results), so that one reader
// defines them: this command only runs that module, with the package path and the interpreter
// fixed when stewartlab was built. Its options, --help and exit codes are the module's.
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "commands.hpp"

namespace stewartlab::cli {

int export_command(const std::vector<std::string>& args) {
  const std::string package_dir = STEWARTLAB_PYTHON_PACKAGE_DIR;
  const char* old_path = std::getenv("PYTHONPATH");
  const std::string python_path =
      package_dir + (old_path && *old_path ? std::string(":") + old_path : std::string());
  ::setenv("PYTHONPATH", python_path.c_str(), 1);
  std::vector<std::string> words = {STEWARTLAB_ANALYSIS_PYTHON, "-m", "stewartlab.export"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  ::execv(argv[0], argv.data());
  // Only reached when the interpreter cannot be run.
  std::cerr << "stewartlab export: error: cannot run " << words[0] << " (" << std::strerror(errno)
            << "); export needs Python 3 with h5py, NumPy, SciPy and pandas (Debian: "
               "python3-h5py python3-pandas python3-scipy), configured as "
               "STEWARTLAB_ANALYSIS_PYTHON when stewartlab is built\n";
  return kExitFailure;
}

}  // namespace stewartlab::cli
