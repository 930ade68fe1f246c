#include "law_library_options.hpp"

#include <filesystem>

#include "stewartlab/laws/law_libraries.hpp"

namespace po = boost::program_options;

namespace stewartlab::cli {

namespace {

std::vector<std::string> given(const po::variables_map& vm, const char* option) {
  return vm.count(option) ? vm[option].as<std::vector<std::string>>() : std::vector<std::string>{};
}

}  // namespace

void add_law_library_options(po::options_description& options) {
  // clang-format off
  options.add_options()
      ("plugin", po::value<std::vector<std::string>>()->composing(),
       "LIB.so: load the control laws of this law plugin (stewartlab_add_law_plugin; "
       "docs/guide/own-controller.md), recorded in the results file; repeatable")
      ("python-law", po::value<std::vector<std::string>>()->composing(),
       "FILE.py: import this Python file, which registers its laws with "
       "stewartlab.register_law, in an interpreter embedded in the command; repeatable");
  // clang-format on
}

void read_law_library_options(const po::variables_map& vm, StudyOverrides& overrides) {
  overrides.plugins = given(vm, "plugin");
  overrides.python_laws = given(vm, "python-law");
}

void load_law_library_options(const po::variables_map& vm) {
  for (const auto& [option, kind] : {std::pair{"plugin", LawLibraryKind::plugin},
                                     std::pair{"python-law", LawLibraryKind::python}}) {
    for (const std::string& file : given(vm, option)) {
      load_law_library(kind, std::filesystem::absolute(file).lexically_normal().string());
    }
  }
}

}  // namespace stewartlab::cli
